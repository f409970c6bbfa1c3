// Tangled from lit/trace.nw by notangle; do not edit: edit lit/trace.nw and run make tangle.
#line 1550 "lit/trace.nw"
#include "../support/prelude.hpp"
#include "../support/ode_reference.hpp"
#include <numbers>
#include <random>
#include "verimob/lohner.hpp"
#include "verimob/models/double_pendulum.hpp"
#include "verimob/models/four_bar.hpp"
#include "verimob/taylor_model.hpp"
#include "verimob/trace.hpp"

namespace {
// <<Make the traces of the double pendulum for the tests>>
#line 1575 "lit/trace.nw"
const Trace& pendulum_trace(bool simplify = true) {
    static const Trace simplified = trace_model<DoublePendulum>(DoublePendulumParams{}, paper_nominal_state());
    static const Trace raw = trace_model<DoublePendulum>(DoublePendulumParams{}, paper_nominal_state(), 0.0,
                                                         TraceOptions{false});
    return simplify ? simplified : raw;
}
const Trace& pendulum_trace_without_identity() {
    static const Trace tr = trace_model<DoublePendulum>(DoublePendulumParams{}, paper_nominal_state(), 0.0,
                                                        TraceOptions{true, false});
    return tr;
}
Eigen::VectorXd random_state(std::mt19937& gen) {
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-4.0, 4.0);
    Eigen::VectorXd x(4);
    x << angle(gen), angle(gen), rate(gen), rate(gen);
    return x;
}
verimob::test::BigVec big_state(const Eigen::VectorXd& x) {
    verimob::test::BigVec b;
    for (Eigen::Index i = 0; i < x.size(); ++i) b.push_back(Big(x(i)));
    return b;
}
#line 1562 "lit/trace.nw"
}  // namespace

// <<Test that the replay in double is the element model bit for bit>>
#line 1600 "lit/trace.nw"
TEST_CASE("trace: the replay in double is the element model bit for bit", "[trace][double]") {
    const DoublePendulum<double> model;
    std::mt19937 gen(19);
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::VectorXd x = random_state(gen);
        const double t = 0.01 * trial;
        const Eigen::VectorXd untraced = model.system.rhs(x, t);
        for (bool simplify : {true, false}) {
            const Eigen::VectorXd traced = pendulum_trace(simplify)(x, t);
            for (int i = 0; i < 4; ++i) {
                INFO("state " << x.transpose() << ", component " << i << ", simplified " << simplify);
                CHECK(std::bit_cast<std::uint64_t>(traced(i)) == std::bit_cast<std::uint64_t>(untraced(i)));
            }
        }
        const verimob::test::BigVec ref = verimob::test::double_pendulum_big(big_state(x));
        const Eigen::VectorXd traced = pendulum_trace()(x, t);
        for (int i = 2; i < 4; ++i) {
            const double r = ref[static_cast<std::size_t>(i)].to_double();
            CHECK(std::fabs(traced(i) - r) <= 1e-12 * (1.0 + std::fabs(r)));
        }
    }
}
// <<Test that the replay in intervals encloses the closed form>>
#line 1629 "lit/trace.nw"
TEST_CASE("trace: the replay in intervals encloses the closed form", "[trace][interval]") {
    const ModelFamily<DoublePendulum, DoublePendulumParams> family({}, Evaluation::untraced);
    std::mt19937 gen(20);
    for (int trial = 0; trial < 40; ++trial) {
        const Eigen::VectorXd x = random_state(gen);
        IVector box(4);
        for (int i = 0; i < 4; ++i) box(i) = Interval(x(i) - 1e-3, x(i) + 1e-3);
        const IVector traced = pendulum_trace()(box, Interval(0.0));
        const IVector plain = pendulum_trace_without_identity()(box, Interval(0.0));
        const IVector untraced = family(box, Interval(0.0));
        for (int corner = 0; corner < 16; ++corner) {
            Eigen::VectorXd p(4);
            for (int i = 0; i < 4; ++i) p(i) = (corner >> i & 1) ? box(i).upper() : box(i).lower();
            const verimob::test::BigVec ref = verimob::test::double_pendulum_big(big_state(p));
            for (int i = 0; i < 4; ++i) {
                CHECK(verimob::test::inside(ref[static_cast<std::size_t>(i)], traced(i).lower(), traced(i).upper()));
                CHECK(verimob::test::inside(ref[static_cast<std::size_t>(i)], plain(i).lower(), plain(i).upper()));
            }
        }
        for (int i = 0; i < 4; ++i) {                // fewer operations, the same interval results
            CHECK(plain(i).lower() == untraced(i).lower());
            CHECK(plain(i).upper() == untraced(i).upper());
        }
        for (int i = 2; i < 4; ++i) {                // the identity removes overestimation here
            INFO("trial " << trial << ", component " << i << ": " << traced(i) << " against " << untraced(i));
            CHECK(width(traced(i)) < width(untraced(i)));
        }
    }
}
TEST_CASE("trace: the Taylor coefficients of the replay meet those of the element model", "[trace][taylor]") {
    const ModelFamily<DoublePendulum, DoublePendulumParams> family({}, Evaluation::untraced);
    const IVector x0 = paper_initial_box();
    const auto traced = taylor_coefficients(pendulum_trace(), x0, Interval(0.0), 12);
    const auto untraced = taylor_coefficients(family, x0, Interval(0.0), 12);
    for (int k = 0; k <= 12; ++k)
        for (int i = 0; i < 4; ++i) {
            INFO("coefficient " << k << " of component " << i);
            CHECK(intersect(traced[static_cast<std::size_t>(k)](i), untraced[static_cast<std::size_t>(k)](i)).has_value());
        }
    const Eigen::VectorXd m = paper_nominal_state();
    const auto point = taylor_coefficients(pendulum_trace(), IVector(m.cast<Interval>()), Interval(0.0), 4);
    const verimob::test::BigVec f = verimob::test::double_pendulum_big(big_state(m));
    for (int i = 0; i < 4; ++i)                              // coefficient 1 is f(x0)
        CHECK(verimob::test::inside(f[static_cast<std::size_t>(i)], point[1](i).lower(), point[1](i).upper()));
}
// <<Test the simplifications on small functions>>
#line 1680 "lit/trace.nw"
TEST_CASE("trace: folding, sharing, identities and sin-cos pairs", "[trace][simplify]") {
    const Eigen::VectorXd x0 = Eigen::Vector2d(0.5, -1.25);
    const auto f = [](const auto& x, const auto& t) {
        using U = typename std::decay_t<decltype(x)>::Scalar;
        const U c = param_cast<U>(Interval("0.1")) * U(3.0);           // folded: one constant
        VectorX<U> y(2);
        y(0) = (x(0) * x(1) + x(1) * x(0)) * U(1.0) + U(0.0) + c * sin(x(0));   // one product, shared
        y(1) = cos(x(0)) - (-(-t));
        return y;
    };
    const Trace tr = record_trace(f, x0, 0.0);
    // inputs x0, x1, t; the constant; x0 x1; the sum; sin-cos pair (2); c sin; y0; y1
    CHECK(tr.size() == 11);
    CHECK(tr.statistics().sin_cos_pairs == 1);
    CHECK(tr.statistics().constants == 1);
    const Trace raw = record_trace(f, x0, 0.0, TraceOptions{false});
    CHECK(raw.size() > tr.size());
    const IVector xi = Eigen::Vector2d(0.3, 0.7).cast<Interval>();
    const IVector yi = tr(xi, Interval(0.2));
    CHECK(verimob::test::inside(Big(2.0) * Big(0.3) * Big(0.7) + Big("0.3") * sin(Big(0.3)), yi(0).lower(), yi(0).upper()));
    CHECK(verimob::test::inside(cos(Big(0.3)) - Big(0.2), yi(1).lower(), yi(1).upper()));
    const Eigen::VectorXd yd = tr(Eigen::VectorXd(Eigen::Vector2d(0.3, 0.7)), 0.2);
    const Eigen::VectorXd yu = f(Eigen::VectorXd(Eigen::Vector2d(0.3, 0.7)), 0.2);
    CHECK(yd(0) == yu(0));
    CHECK(yd(1) == yu(1));
}
// <<Test the identity of sine and cosine on small functions>>
#line 1716 "lit/trace.nw"
TEST_CASE("trace: enclosure replays use sin^2 + cos^2 = 1", "[trace][simplify]") {
    const auto f = [](const auto& x, const auto&) {
        using U = typename std::decay_t<decltype(x)>::Scalar;
        VectorX<U> y(3);
        y(0) = sqr(sin(x(0))) + cos(x(0)) * cos(x(0));
        y(1) = x(1) * sqr(sin(x(0))) + x(1) * sqr(cos(x(0))) - x(1);
        y(2) = U(1.0) - sin(x(0)) * sin(x(0));
        return y;
    };
    const Eigen::Vector3d x0(0.5, 2.0, 0.0);                      // y does not use x(2)
    const Trace tr = record_trace(f, x0);
    const Trace plain = record_trace(f, x0, 0.0, TraceOptions{true, false});
    CHECK(tr.statistics().identities == 4);                        // y0, y2, and y1 with its inner sum
    CHECK(plain.statistics().identities == 0);
    IVector box(3);
    box << Interval(-1.0, 1.0), Interval(-3.0, 5.0), Interval(0.0);
    const IVector y = tr(box, Interval(0.0)), yp = plain(box, Interval(0.0));
    CHECK((y(0).lower() == 1.0 && y(0).upper() == 1.0));
    CHECK((y(1).lower() == 0.0 && y(1).upper() == 0.0));
    CHECK(width(yp(0)) > 0.5);
    CHECK(width(yp(1)) > 5.0);
    CHECK(subset(sqr(cos(Interval(-1.0, 1.0))), y(2)));           // c^2: the same enclosure
    CHECK(width(y(2)) <= width(sqr(cos(Interval(-1.0, 1.0)))));
    const Eigen::Vector3d p(0.3, 0.7, 0.0);
    const Eigen::VectorXd yd = tr(Eigen::VectorXd(p), 0.0), yf = f(Eigen::VectorXd(p), 0.0);
    for (int i = 0; i < 3; ++i) CHECK(std::bit_cast<std::uint64_t>(yd(i)) == std::bit_cast<std::uint64_t>(yf(i)));
    const auto g = [](const auto& x, const auto&) {
        using U = typename std::decay_t<decltype(x)>::Scalar;
        VectorX<U> d(1);
        d(0) = sqr(sin(x(0))) - sqr(cos(x(0)));
        return d;
    };
    CHECK(record_trace(g, Eigen::VectorXd::Constant(1, 0.5)).statistics().identities == 0);
}
// <<Test that a failing guard is reported>>
#line 1753 "lit/trace.nw"
TEST_CASE("trace: a branch that does not hold for the state is reported", "[trace][guard]") {
    const auto f = [](const auto& x, const auto&) {
        using U = typename std::decay_t<decltype(x)>::Scalar;
        VectorX<U> y(1);
        y(0) = certainly_positive(x(0)) ? U(sqrt(x(0))) : U(-x(0));
        return y;
    };
    const Trace tr = record_trace(f, Eigen::VectorXd::Constant(1, 4.0));
    CHECK(tr.statistics().guards == 1);
    CHECK(tr(Eigen::VectorXd(Eigen::VectorXd::Constant(1, 9.0)), 0.0)(0) == 3.0);
    CHECK_THROWS_AS(tr(Eigen::VectorXd(Eigen::VectorXd::Constant(1, -1.0)), 0.0), TraceBranchError);
    CHECK_THROWS_WITH(tr(IVector(IVector::Constant(1, Interval(-1.0, 1.0))), Interval(0.0)),
                      Contains("does not hold for this state") && Contains("certainly_positive"));
    // the pendulum: a box so wide that the preconditioned mass matrix has a pivot not certainly positive
    IVector wide(4);
    for (int i = 0; i < 4; ++i) wide(i) = Interval(-3.0, 3.0);
    CHECK_THROWS_WITH(pendulum_trace()(wide, Interval(0.0)), Contains("mass matrix") && Contains("pivot"));
    Eigen::VectorXd nan_state = paper_nominal_state();
    nan_state(1) = std::nan("");
    CHECK_THROWS_WITH(pendulum_trace()(nan_state, 0.0), Contains("is_finite_value"));
    CHECK_THROWS_AS(pendulum_trace()(Eigen::VectorXd(Eigen::VectorXd::Zero(3)), 0.0), TraceError);
}
// <<Test Lohner's method on the traced double pendulum>>
#line 1778 "lit/trace.nw"
TEST_CASE("trace: Lohner's method on the traced double pendulum contains 200-bit solutions", "[trace][lohner]") {
    const IvpResult r = LohnerIntegrator(pendulum_trace()).integrate(paper_initial_box(), 0.0, 2.0);
    INFO("break-down at " << r.t_reached << ": " << to_string(r.status) << " " << r.message);
    CHECK(r.t_reached > 0.558);
    verimob::test::check_pendulum_run(r, paper_initial_box(), 1);
}
// <<Test that a model family replays its trace by default>>
#line 1795 "lit/trace.nw"
TEST_CASE("trace: a model family replays its trace by default", "[trace][family]") {
    static_assert(replays_trace<double>() && replays_trace<Interval>() && replays_trace<TaylorModel>());
    static_assert(replays_trace<T<Interval>>() && replays_trace<F<T<Interval>>>() && replays_trace<T<F<Interval>>>());
    static_assert(!replays_trace<Traced>() && !replays_trace<Big>() && !replays_trace<long double>());
    const ModelFamily<DoublePendulum, DoublePendulumParams> family;
    const ModelFamily<DoublePendulum, DoublePendulumParams> elements = family.untraced();
    CHECK(family.trace().current() == nullptr);                 // nothing recorded before the first call
    std::mt19937 gen(21);
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::VectorXd x = random_state(gen);
        const Eigen::VectorXd a = family(x, 0.0), b = elements(x, 0.0);
        for (int i = 0; i < 4; ++i) CHECK(std::bit_cast<std::uint64_t>(a(i)) == std::bit_cast<std::uint64_t>(b(i)));
        IVector box(4);
        for (int i = 0; i < 4; ++i) box(i) = Interval(x(i) - 1e-3, x(i) + 1e-3);
        const IVector A = family(box, Interval(0.0)), B = pendulum_trace()(box, Interval(0.0));
        for (int i = 0; i < 4; ++i) CHECK((A(i).lower() == B(i).lower() && A(i).upper() == B(i).upper()));
        CHECK(contains(A, b));
    }
    REQUIRE(family.trace().current() != nullptr);
    CHECK(family.trace().current()->size() == pendulum_trace().size());
    CHECK(family.trace().recordings() == 1);
    CHECK(family.trace().fallbacks() == 0);
    CHECK(elements.trace().current() == nullptr);
    CHECK_THAT(family.trace().status(), Contains("replays a trace of"));
    Eigen::VectorXd nan_state = paper_nominal_state();
    nan_state(1) = std::nan("");
    CHECK_THROWS_AS(family(nan_state, 0.0), MechanicsError);    // the elements' error, not the guard's
    CHECK(family.trace().fallbacks() == 1);
}
// <<Test that a family follows the four-bar's branches through a revolution>>
#line 1832 "lit/trace.nw"
TEST_CASE("trace: a family follows the four-bar's branches through a revolution", "[trace][family][closedloop]") {
    const ModelFamily<FourBar, FourBarParams> family;
    const ModelFamily<FourBar, FourBarParams> elements = family.untraced();
    int evaluated = 0;
    for (int k = 0; k < 720; ++k) {
        const Eigen::VectorXd x = Eigen::Vector2d(0.5 * k * std::numbers::pi / 180.0, 1.0);
        Eigen::VectorXd b;
        try {
            b = elements(x, 0.0);
        } catch (const MechanicsError&) {
            CHECK_THROWS_AS(family(x, 0.0), MechanicsError);     // the loop does not close: the same error
            continue;
        }
        const Eigen::VectorXd a = family(x, 0.0);
        ++evaluated;
        for (int i = 0; i < 2; ++i) CHECK(std::bit_cast<std::uint64_t>(a(i)) == std::bit_cast<std::uint64_t>(b(i)));
    }
    CHECK(evaluated > 360);
    CHECK(family.trace().recordings() > 1);                      // the branches changed ...
    CHECK(family.trace().recordings() <= FamilyTrace::max_recordings);
    INFO(family.trace().status());
    CHECK(family.trace().recordings() < 8);                      // ... a few times, not at every angle
    CHECK(family.trace().current() != nullptr);
}
