// Tangled from lit/verifieddae.nw by notangle; do not edit: edit lit/verifieddae.nw and run make tangle.
#line 2580 "lit/verifieddae.nw"
#include "../support/prelude.hpp"
#include <random>
#include "verimob/idas.hpp"
#include "verimob/models/four_bar_dae.hpp"
#include "verimob/models/spatial_four_bar_dae.hpp"
#include "verimob/verified_dae.hpp"
namespace {
// <<Evaluate the pendulum's closed form in 200 bits>>
#line 1971 "lit/verifieddae.nw"
struct PendulumState { Big x, y, vx, vy, lambda; };
struct PendulumClosedForm {
    Big g{"9.81"}, L{1.0}, k, kp, K, omega;
    explicit PendulumClosedForm(double phi0) {
        k = sin(Big(phi0) / Big(2.0));
        kp = sqrt(Big(1.0) - k * k);
        Big a(1.0), b = kp;
        for (int n = 0; n < 12; ++n) { const Big an = (a + b) / Big(2.0); b = sqrt(a * b); a = an; }
        K = test::big_pi() / (Big(2.0) * a);
        omega = sqrt(g / L);
    }
    double period() const { return (Big(4.0) * K / omega).to_double(); }
    PendulumState at(double t) const {
        
// <<Compute sn and cn by the descending Landen transformation>>
#line 1996 "lit/verifieddae.nw"
const Big u = K - omega * Big(t);
std::vector<Big> as{Big(1.0)}, cs{k};
Big b = kp;
while (cmp(abs(cs.back()), 1e-50) > 0) {
    REQUIRE(cs.size() < 40);                     // quadratic convergence: a handful of steps
    const Big a = as.back();
    cs.push_back((a - b) / Big(2.0));
    as.push_back((a + b) / Big(2.0));
    b = sqrt(a * b);
}
const int N = int(as.size()) - 1;
Big phi = pow(Big(2.0), N) * as.back() * u;
for (int n = N; n >= 1; --n) phi = (phi + asin(cs[std::size_t(n)] * sin(phi) / as[std::size_t(n)])) / Big(2.0);
#line 1985 "lit/verifieddae.nw"
        const Big theta = Big(2.0) * asin(k * sin(phi)), thetad = -(Big(2.0) * k * omega * cos(phi));
        PendulumState s{L * sin(theta), L * cos(theta), {}, {}, {}};
        s.vx = L * cos(theta) * thetad;
        s.vy = -(L * sin(theta) * thetad);
        s.lambda = (s.vx * s.vx + s.vy * s.vy + g * s.y) / (Big(2.0) * L * L);
        return s;
    }
};
// <<Set the pendulum up from its initial angle>>
#line 2017 "lit/verifieddae.nw"
VerifiedDaeResult run_pendulum(const Interval& phi, const std::vector<double>& outputs, int pieces = 1,
                               bool taylor_models = false) {
    VerifiedDaeOptions o;
    o.outputs = outputs;
    o.max_pieces = o.initial_pieces = pieces;
    const VerifiedDaeIntegrator<CartesianPendulum> solver(CartesianPendulum{}, o);
    MechanicalInitialSet x0{IVector(2), IVector(2), {true, false}, {true, false}};
    x0.q << sin(phi), Interval(std::cos(mid(phi)));
    x0.v << Interval(0.0), Interval(0.0);
    return taylor_models ? solver.integrate_with_taylor_models(x0, 0.0, outputs.back())
                         : solver.integrate(x0, 0.0, outputs.back());
}
std::vector<double> quarter_periods(double T, int periods) {
    std::vector<double> t;
    for (int k = 1; k <= 4 * periods; ++k) t.push_back(k * (T / 4));
    return t;
}
bool inside(const VerifiedDaeOutput& o, const PendulumState& s) {
    const auto in = [](const Interval& v, const Big& b) { return test::inside(b, v.lower(), v.upper()); };
    return in(o.state(0), s.x) && in(o.state(1), s.y) && in(o.state(2), s.vx) && in(o.state(3), s.vy) &&
           in(o.lambda(0), s.lambda);
}
double max_width(const IVector& x) {
    double w = 0.0;
    for (Eigen::Index i = 0; i < x.size(); ++i) w = std::max(w, width(x(i)));
    return w;
}
// <<Set the pendulum up on the curve of its initial angle>>
#line 2146 "lit/verifieddae.nw"
MechanicalInitialCurve pendulum_curve(const Interval& phi, int order) {
    const TaylorModel theta = TaylorModel::variable(order, 2, 0, phi), zero = TaylorModel::constant(order, 2, Interval(0.0));
    MechanicalInitialCurve c{VectorX<TaylorModel>(2), VectorX<TaylorModel>(2), {true, false}, {true, false}};
    c.q << sin(theta), cos(theta);                       // L = 1; y is a guess, the proof determines it
    c.v << zero, zero;
    return c;
}
VerifiedDaeResult run_pendulum_curve(const Interval& phi, const std::vector<double>& outputs) {
    VerifiedDaeOptions o;
    o.outputs = outputs;
    const VerifiedDaeIntegrator<CartesianPendulum> solver(CartesianPendulum{}, o);
    return solver.integrate_with_taylor_models(pendulum_curve(phi, o.taylor_models.order), 0.0, outputs.back());
}
// <<Check seeded angles of the uncertain interval against their closed forms>>
#line 2076 "lit/verifieddae.nw"
void check_sampled_angles(const VerifiedDaeResult& r, const Interval& Phi, int draws, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pick(Phi.lower(), Phi.upper());
    std::vector<double> samples{Phi.lower(), Phi.upper()};
    for (int s = 0; s < draws; ++s) samples.push_back(pick(rng));
    for (const double phi : samples) {
        const PendulumClosedForm exact(phi);
        for (const VerifiedDaeOutput& o : r.outputs) {
            INFO("phi0 = " << phi << ", t = " << o.t);
            CHECK(inside(o, exact.at(o.t)));
        }
    }
}
// <<Define mechanical DAEs that the integrator must refuse>>
#line 2342 "lit/verifieddae.nw"
CartesianPendulum without_length() {
    CartesianPendulum p;
    p.length = Interval(0.0);
    return p;
}
struct DetachedConstraint : CartesianPendulum {
    template <class S> void constraint(const S& t, const VectorX<S>&, VectorX<S>& g) const {
        g.resize(1);
        g(0) = t - 1.0;
    }
    template <class S> void constraint_jacobian(const S&, const VectorX<S>&, MatrixX<S>& G) const {
        G = MatrixX<S>::Zero(1, 2);
    }
};
template <class M> VerifiedDaeResult run_from(const M& m, double x, double y) {
    VerifiedDaeOptions o;
    o.outputs = {0.5};
    MechanicalInitialSet x0{IVector(2), IVector(2), {true, false}, {true, false}};
    x0.q << Interval(x), Interval(y);
    x0.v << Interval(0.0), Interval(0.0);
    return VerifiedDaeIntegrator<M>(m, o).integrate(x0, 0.0, 1.0);
}
// <<Evaluate the four-bar in minimal coordinates by Freudenstein's relation in 200 bits>>
#line 2438 "lit/verifieddae.nw"
using BigState = std::vector<Big>;
struct FreudensteinFourBar {
    Big l1{1.0}, l2{1.0}, a{1.0}, coupler{"1.2"}, m1{1.0}, m2{1.0}, g{"9.81"};
    struct Closure { Big p2, d1, d2; };                // phi2 and its derivatives in phi1
    Closure closure(const Big& p1) const {
        const Big two(2.0), s1 = sin(p1), c1 = cos(p1);
        const Big A = two * l2 * (a - l1 * s1), B = -(two * l1 * l2 * c1);
        const Big C = coupler * coupler - a * a + two * a * l1 * s1 - l1 * l1 - l2 * l2;
        const Big root = sqrt(A * A + B * B - C * C);
        REQUIRE(cmp(A * A + B * B - C * C, 0.0) > 0);  // the loop closes
        REQUIRE(cmp(A + root, 0.0) > 0);               // and phi2 stays off the branch point pi
        const Big p2 = two * atan((C - B) / (A + root)), s2 = sin(p2), c2 = cos(p2);
        const Big A1 = -(two * l1 * l2 * c1), B1 = two * l1 * l2 * s1, C1 = two * a * l1 * c1;
        const Big A2 = B1, B2 = -A1, C2 = -(two * a * l1 * s1);
        const Big F1 = A1 * s2 + B1 * c2 - C1, F2 = A * c2 - B * s2;
        const Big F11 = A2 * s2 + B2 * c2 - C2, F12 = A1 * c2 - B1 * s2, F22 = -(A * s2 + B * c2);
        const Big d1 = -(F1 / F2);
        return {p2, d1, -((F11 + two * F12 * d1 + F22 * d1 * d1) / F2)};
    }
    
// <<Write Lagrange's equation and the full state of the four-bar in 200 bits>>
#line 2462 "lit/verifieddae.nw"
BigState rhs(const BigState& y) const {                // y = (phi1, phi1')
    const Closure c = closure(y[0]);
    const Big M = m1 * l1 * l1 + m2 * l2 * l2 * c.d1 * c.d1, dM = Big(2.0) * m2 * l2 * l2 * c.d1 * c.d2;
    const Big dV = g * (m1 * l1 * sin(y[0]) + m2 * l2 * sin(c.p2) * c.d1);
    return {y[1], (-(Big(0.5) * dM * y[1] * y[1]) - dV) / M};
}
struct State { Big p1, p2, w1, w2, lambda; };
State state(const BigState& y) const {
    const Closure c = closure(y[0]);
    const Big acc1 = rhs(y)[1], acc2 = c.d2 * y[1] * y[1] + c.d1 * acc1;
    const Big s1 = sin(y[0]), c1 = cos(y[0]), s2 = sin(c.p2), c2 = cos(c.p2);
    const Big dy = a + l2 * s2 - l1 * s1, dz = l1 * c1 - l2 * c2;
    const Big G1 = -(l1 * (dy * c1 + dz * s1)), G2 = l2 * (dy * c2 + dz * s2);
    const Big r1 = m1 * l1 * l1 * acc1 + m1 * g * l1 * s1, r2 = m2 * l2 * l2 * acc2 + m2 * g * l2 * s2;
    return {y[0], c.p2, y[1], c.d1 * y[1], -((G1 * r1 + G2 * r2) / (G1 * G1 + G2 * G2))};
}
#line 2458 "lit/verifieddae.nw"
};
// <<Integrate by Gragg's extrapolated midpoint rule in 200 bits>>
#line 2496 "lit/verifieddae.nw"
template <class Rhs> BigState gragg_midpoint(const Rhs& f, const BigState& y, const Big& H, int n) {
    const Big h = H / Big(double(n)), two_h = Big(2.0) * h;
    BigState previous = y, current = y;
    const BigState f0 = f(y);
    for (std::size_t i = 0; i < y.size(); ++i) current[i] = y[i] + h * f0[i];
    for (int m = 1; m < n; ++m) {
        const BigState fm = f(current);
        for (std::size_t i = 0; i < y.size(); ++i) previous[i] = previous[i] + two_h * fm[i];
        std::swap(previous, current);
    }
    return current;
}
template <class Rhs> BigState extrapolated_step(const Rhs& f, const BigState& y, const Big& H, int k = 12) {
    std::vector<BigState> T;                           // the last row of the Aitken--Neville table
    for (int j = 1; j <= k; ++j) {
        std::vector<BigState> row{gragg_midpoint(f, y, H, 2 * j)};
        for (int i = 1; i < j; ++i) {
            const Big ratio = Big(double(j)) / Big(double(j - i)), factor = ratio * ratio - Big(1.0);
            BigState next = row.back();
            for (std::size_t c = 0; c < y.size(); ++c) next[c] = next[c] + (next[c] - T[std::size_t(i - 1)][c]) / factor;
            row.push_back(next);
        }
        T = std::move(row);
    }
    return T.back();
}
template <class Rhs>
std::vector<BigState> trajectory(const Rhs& f, BigState y, const std::vector<double>& outputs, int substeps) {
    std::vector<BigState> at;
    double t = 0.0;
    for (const double t1 : outputs) {
        const Big H = (Big(t1) - Big(t)) / Big(double(substeps));
        for (int s = 0; s < substeps; ++s) y = extrapolated_step(f, y, H);
        at.push_back(y);
        t = t1;
    }
    return at;
}
#line 2594 "lit/verifieddae.nw"
}  // namespace
// <<Test the pendulum over ten periods with point data>>
#line 2053 "lit/verifieddae.nw"
TEST_CASE("the verified DAE integrator holds the pendulum's closed form over ten periods", "[verifieddae][integrator]") {
    const double phi0 = 1.0;
    const PendulumClosedForm exact(phi0);
    const std::vector<double> t = quarter_periods(exact.period(), 10);
    const VerifiedDaeResult r = run_pendulum(Interval(phi0), t);
    INFO(r.message);
    REQUIRE(r.completed());
    REQUIRE(r.outputs.size() == t.size());
    CHECK(r.initial.proved());
    for (const VerifiedDaeOutput& o : r.outputs) {
        INFO("t = " << o.t);
        CHECK(inside(o, exact.at(o.t)));
        for (Eigen::Index i = 0; i < 4; ++i) CHECK(width(o.state(i)) <= width(o.ode(i)));
    }
    CHECK(max_width(r.at(t[3]).state) <= 1e-10);
}
// <<Test a seeded campaign over the uncertain angle>>
#line 2097 "lit/verifieddae.nw"
TEST_CASE("a seeded campaign over phi0 +- 1e-3 stays inside the enclosures", "[verifieddae][campaign]") {
    const double phi0 = 1.0;
    const Interval Phi(phi0 - 1e-3, phi0 + 1e-3);
    const std::vector<double> t = quarter_periods(PendulumClosedForm(phi0).period(), 2);
    const VerifiedDaeResult r = run_pendulum(Phi, t, 8);
    INFO(r.message);
    REQUIRE(r.completed());
    check_sampled_angles(r, Phi, 24, 20261220);
}
// <<Test the Taylor-model route over the uncertain angle as one box>>
#line 2113 "lit/verifieddae.nw"
TEST_CASE("the Taylor-model route holds the pendulum over phi0 +- 1e-3 without splitting", "[verifieddae][campaign]") {
    const double phi0 = 1.0;
    const Interval Phi(phi0 - 1e-3, phi0 + 1e-3);
    const std::vector<double> t = quarter_periods(PendulumClosedForm(phi0).period(), 1);
    const VerifiedDaeResult r = run_pendulum(Phi, t, 1, true);
    INFO(r.message);
    REQUIRE(r.completed());
    REQUIRE(r.outputs.size() == t.size());
    check_sampled_angles(r, Phi, 8, 20261224);
}
// <<Test the Taylor-model route from the curve of the uncertain angle>>
#line 2162 "lit/verifieddae.nw"
TEST_CASE("the Taylor-model route from the curve holds the pendulum over phi0 +- 1e-3, tightly", "[verifieddae][campaign][curve]") {
    const double phi0 = 1.0;
    const Interval Phi(phi0 - 1e-3, phi0 + 1e-3);
    const std::vector<double> t = quarter_periods(PendulumClosedForm(phi0).period(), 10);
    const VerifiedDaeResult r = run_pendulum_curve(Phi, t);
    INFO(r.message);
    REQUIRE(r.completed());
    REQUIRE(r.outputs.size() == t.size());
    std::vector<std::vector<PendulumState>> states(t.size());
    for (int k = 0; k < 10; ++k) {
        const PendulumClosedForm exact(Phi.lower() + k * (Phi.upper() - Phi.lower()) / 9);
        for (std::size_t n = 0; n < t.size(); ++n) states[n].push_back(exact.at(t[n]));
    }
    const auto component = [](const PendulumState& s, int i) { return i == 0 ? s.x : i == 1 ? s.y : i == 2 ? s.vx : s.vy; };
    for (std::size_t n = 0; n < t.size(); ++n) {
        const VerifiedDaeOutput& o = r.outputs[n];
        for (const PendulumState& s : states[n]) {
            INFO("t = " << o.t);
            CHECK(inside(o, s));
        }
        std::vector<Big> hull;
        for (int i = 0; i < 4; ++i) {
            Big lo = component(states[n][0], i), hi = lo;
            for (const PendulumState& s : states[n]) {
                if (cmp(component(s, i), lo) < 0) lo = component(s, i);
                if (cmp(component(s, i), hi) > 0) hi = component(s, i);
            }
            hull.push_back(hi - lo);
        }
        Big size = hull[0];
        for (const Big& h : hull) size = cmp(h, size) > 0 ? h : size;
        for (int i = 0; i < 4; ++i) {
            INFO("t = " << o.t << ", component " << i << ": " << o.state(i) << ", sampled hull " << hull[std::size_t(i)].to_double());
            CHECK(cmp(Big(width(o.state(i))) - hull[std::size_t(i)] - Big(0.01) * size, 1e-12) <= 0);
        }
    }
}
// <<Test the bad input of the verified integrator>>
#line 2367 "lit/verifieddae.nw"
TEST_CASE("the verified DAE integrator names inconsistent, structurally bad and singular input", "[verifieddae][bad]") {
    const VerifiedDaeResult far = run_from(CartesianPendulum{}, 1.5, 0.5);
    CHECK(far.status == VerifiedDaeStatus::InconsistentInitialSet);
    CHECK_THAT(far.message, Contains("no consistent initial set proved at t = 0"));
    CHECK(far.outputs.empty());

    const VerifiedDaeResult detached = run_from(DetachedConstraint{}, 0.6, 0.8);
    CHECK(detached.status == VerifiedDaeStatus::StructuralFailure);
    CHECK_THAT(detached.message, Contains("structurally singular"));

    const VerifiedDaeResult collapsed = run_from(without_length(), 0.0, 0.0);
    CHECK(collapsed.status == VerifiedDaeStatus::SingularSystemJacobian);
    CHECK_THAT(collapsed.message, Contains("rank 2 of 3"));

    const VerifiedDaeIntegrator<CartesianPendulum> solver(CartesianPendulum{});
    const MechanicalInitialSet short_set{IVector(1), IVector(2), {true}, {true, false}};
    CHECK_THROWS_WITH(solver.integrate(short_set, 0.0, 1.0), Contains("needs 2 positions"));
    VerifiedDaeOptions late;
    late.outputs = {2.0};
    MechanicalInitialSet x0{IVector::Constant(2, Interval(0.6)), IVector::Zero(2), {true, false}, {true, false}};
    CHECK_THROWS_WITH(VerifiedDaeIntegrator<CartesianPendulum>(CartesianPendulum{}, late).integrate(x0, 0.0, 1.0),
                      Contains("output time 2"));
}
// <<Test the bad input of the curve route>>
#line 2208 "lit/verifieddae.nw"
TEST_CASE("initial curves that do not fit are refused", "[verifieddae][bad][curve]") {
    const Interval Phi(1.0 - 1e-3, 1.0 + 1e-3);
    VerifiedDaeOptions o;
    o.outputs = {0.5};
    const VerifiedDaeIntegrator<CartesianPendulum> solver(CartesianPendulum{}, o);
    const MechanicalInitialCurve c = pendulum_curve(Phi, o.taylor_models.order);
    MechanicalInitialCurve both = c;
    both.v_given = {true, true};
    CHECK_THROWS_WITH(solver.integrate_with_taylor_models(both, 0.0, 0.5),
                      Contains("one determined position and one determined velocity per constraint"));
    CHECK_THROWS_WITH(solver.integrate_with_taylor_models(pendulum_curve(Phi, 6), 0.0, 0.5), Contains("needs order 10"));
    VerifiedDaeOptions split = o;
    split.max_pieces = split.initial_pieces = 2;
    CHECK_THROWS_WITH(VerifiedDaeIntegrator<CartesianPendulum>(CartesianPendulum{}, split)
                          .integrate_with_taylor_models(c, 0.0, 0.5),
                      Contains("one piece"));
    MechanicalInitialCurve far = c;
    far.q(0) = TaylorModel::variable(o.taylor_models.order, 2, 0, Interval(1.4, 1.5));
    const VerifiedDaeResult r = solver.integrate_with_taylor_models(far, 0.0, 0.5);
    CHECK(r.status == VerifiedDaeStatus::InconsistentInitialSet);
    CHECK(r.outputs.empty());
}
// <<Test the stabilised underlying ODE against the closed form of its residual>>
#line 2254 "lit/verifieddae.nw"
TEST_CASE("the stabilised underlying ODE damps the constraint as its closed form says", "[verifieddae][stabilisation]") {
    const Interval h0(0.0009765625), hd0(1.015625), alpha(1.5);
    IVector x0(4);
    x0 << Interval(0.625), Interval(0.78125), Interval(0.5), Interval(0.25);
    std::vector<double> t;
    for (int k = 1; k <= 10; ++k) t.push_back(0.5 * k);
    LohnerOptions lo = underlying_ode_defaults();
    lo.stop_at = t;
    double plain_end = 0.0, damped_end = 0.0;
    for (const bool damped : {false, true}) {
        const UnderlyingOde<CartesianPendulum> ode(CartesianPendulum{},
                                                   damped ? ConstraintStabilisation::critical(1.5) : ConstraintStabilisation{});
        const IvpResult r = LohnerIntegrator<UnderlyingOde<CartesianPendulum>>(ode, lo).integrate(x0, 0.0, t.back());
        INFO(r.message);
        REQUIRE(r.completed());
        for (const double tk : t) {
            const Interval T(tk), A = h0, B = hd0 + alpha * h0, e = exp(-alpha * T);
            const Interval h = damped ? (A + B * T) * e : h0 + hd0 * T, hd = damped ? (B - alpha * (A + B * T)) * e : hd0;
            const IVector inv = ode.invariants(r.at(tk), T);
            INFO((damped ? "stabilised" : "plain") << ", t = " << tk << ": g in " << inv(0) << ", closed form " << h);
            CHECK(intersect(inv(0), h).has_value());
            CHECK(intersect(inv(1), hd).has_value());
            CHECK(width(inv(0)) <= 1e-9);
            CHECK(width(inv(1)) <= 1e-9);
        }
        (damped ? damped_end : plain_end) = mag(ode.invariants(r.at(t.back()), Interval(t.back()))(0));
    }
    CHECK(damped_end <= 1e-3 * plain_end);
    CHECK_THROWS_WITH(UnderlyingOde<CartesianPendulum>(CartesianPendulum{}, {-1.0, 0.0}),
                      Contains("finite damping and stiffness >= 0"));
}
// <<Test the spatial four-bar's DAE route against the Taylor DAE solver>>
#line 2299 "lit/verifieddae.nw"
TEST_CASE("the verified DAE route holds the spatial four-bar's motion by the Taylor DAE solver", "[verifieddae][spatial]") {
    const SpatialFourBarDaeModel model;
    VerifiedDaeOptions o;
    o.outputs = {0.1, 0.2};
    MechanicalInitialSet x0{IVector::Zero(7), IVector::Zero(7), std::vector<bool>(7, false), std::vector<bool>(7, false)};
    x0.q_given[0] = x0.v_given[0] = true;
    x0.v(0) = Interval(0.5);
    const VerifiedDaeResult r = VerifiedDaeIntegrator<SpatialFourBarDaeModel>(model, o).integrate(x0, 0.0, 0.2);
    INFO(r.message);
    REQUIRE(r.completed());
    CHECK(r.initial.proved());
    std::vector<std::vector<double>> jet(13);
    for (int j = 0; j < 7; ++j) jet[std::size_t(j)] = {mid(r.initial(j, 0)), mid(r.initial(j, 1))};
    DaetsSettings ds;
    ds.tolerance = 1e-14;
    FixedComponents kept(13);
    for (int j = 0; j < 7; ++j) kept[std::size_t(j)] = {j == 0, j == 0};
    const DaeTrajectory taylor = DaetsIntegrator<SpatialFourBarDaeModel>(model, analyse_structure(model).offsets, ds)
                                     .integrate(0.0, PointJet<double>(jet), DaeOutput::at(o.outputs), InitialValues::Guess, kept);
    REQUIRE(taylor.completed());
    REQUIRE(taylor.t.size() == r.outputs.size());
    for (std::size_t k = 0; k < r.outputs.size(); ++k)
        for (int j = 0; j < 14; ++j) {
            INFO("t = " << r.outputs[k].t << ", state " << j << ": " << r.outputs[k].state(j));
            CHECK(contains(r.outputs[k].state(j), taylor.value(k, j % 7, j / 7)));
            CHECK(width(r.outputs[k].state(j)) <= 1e-11);
        }
}
// <<Test the four-bar's DAE route against Freudenstein's relation>>
#line 2545 "lit/verifieddae.nw"
TEST_CASE("the verified DAE route holds the four-bar's motion by Freudenstein's relation in 200 bits",
          "[verifieddae][four-bar]") {
    const FreudensteinFourBar ref;
    const Big phi1("0.523686971267079");
    CHECK(std::abs(ref.closure(phi1).p2.to_double() - 0.763504826177631) < 1e-15);   // the paper's assembly
    std::vector<double> t;
    for (int k = 1; k <= 20; ++k) t.push_back(k * 0.1);
    VerifiedDaeOptions o;
    o.outputs = t;
    MechanicalInitialSet x0{IVector(2), IVector(2), {true, false}, {true, true}};
    x0.q << four_bar_initial_box()(0), Interval(0.76);
    x0.v << Interval(0.0), Interval(0.0);
    const VerifiedDaeResult r = VerifiedDaeIntegrator<FourBarDaeModel>(FourBarDaeModel{}, o).integrate(x0, 0.0, t.back());
    INFO(r.message);
    REQUIRE(r.completed());
    REQUIRE(r.outputs.size() == t.size());
    const auto f = [&](const BigState& y) { return ref.rhs(y); };
    const std::vector<BigState> coarse = trajectory(f, {phi1, Big(0.0)}, t, 1), fine = trajectory(f, {phi1, Big(0.0)}, t, 2);
    const auto in = [](const Interval& v, const Big& b) { return test::inside(b, v.lower(), v.upper()); };
    for (std::size_t k = 0; k < t.size(); ++k) {
        INFO("t = " << t[k]);
        for (std::size_t i = 0; i < 2; ++i) CHECK(cmp(abs(coarse[k][i] - fine[k][i]), 1e-28) <= 0);
        const FreudensteinFourBar::State s = ref.state(fine[k]);
        const VerifiedDaeOutput& out = r.outputs[k];
        CHECK(in(out.state(0), s.p1));
        CHECK(in(out.state(1), s.p2));
        CHECK(in(out.state(2), s.w1));
        CHECK(in(out.state(3), s.w2));
        CHECK(in(out.lambda(0), s.lambda));
        CHECK(width(out.state(0)) <= 1e-11);
    }
}
