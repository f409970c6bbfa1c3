// Tangled from lit/dae.nw by notangle; do not edit: edit lit/dae.nw and run make tangle.
#line 1093 "lit/dae.nw"
#include "../support/prelude.hpp"
#include "verimob/models/four_bar_dae.hpp"
#include "verimob/mobile_names.hpp"

#include <random>

// <<Write the four-bar's DAE residual by hand>>
#line 1107 "lit/dae.nw"
namespace {
std::vector<double> hand_residual(const double* x, const double* xd, const double* xdd, double lambda) {
    const double l1 = 1, l2 = 1, a = 1, lc = 1.2, m1 = 1, m2 = 1, g = 9.81;
    const double s1 = std::sin(x[0]), c1 = std::cos(x[0]), s2 = std::sin(x[1]), c2 = std::cos(x[1]);
    const double dy = a + l2 * s2 - l1 * s1, dz = -l2 * c2 + l1 * c1;      // p2 - p1
    const double G1 = dy * (-l1 * c1) + dz * (-l1 * s1), G2 = dy * (l2 * c2) + dz * (l2 * s2);
    (void)xd;
    return {m1 * l1 * l1 * xdd[0] + m1 * g * l1 * s1 + G1 * lambda,
            m2 * l2 * l2 * xdd[1] + m2 * g * l2 * s2 + G2 * lambda, 0.5 * (dy * dy + dz * dz - lc * lc)};
}
}  // namespace
// <<Test the four-bar's DAE residual against the hand-written one>>
#line 1121 "lit/dae.nw"
TEST_CASE("the four-bar's DAE residual through the elements is its Lagrange equations", "[dae][four-bar]") {
    const FourBarDaeModel model;
    const MechanicalDaeResidual<FourBarDaeModel> pieces(model);
    REQUIRE(model.size() == 3);
    CHECK(model.variable_names() == std::vector<std::string>{"phi1", "phi2", "lambda1"});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int trial = 0; trial < 20; ++trial) {
        const double x[2] = {u(rng), u(rng)}, xd[2] = {u(rng), u(rng)}, xdd[2] = {u(rng), u(rng)};
        const double lambda = u(rng);
        const PointJet<double> jet({{x[0], xd[0], xdd[0]}, {x[1], xd[1], xdd[1]}, {lambda}});
        const std::vector<double> ref = hand_residual(x, xd, xdd, lambda);
        const std::vector<double> f = evaluate_residual(model, 0.3, jet);
        const std::vector<double> p = evaluate_residual(pieces, 0.3, jet);
        for (int i = 0; i < 3; ++i) {
            CHECK(std::abs(f[i] - ref[i]) < 1e-13 * (1 + std::abs(ref[i])));
            CHECK(std::abs(p[i] - ref[i]) < 1e-13 * (1 + std::abs(ref[i])));
        }
    }
}
// <<Test the paper's Fig. 13 as printed>>
#line 1154 "lit/dae.nw"
TEST_CASE("the paper's Fig. 13 compiles as printed and builds both models", "[dae][fig13]") {
    MoFrame KO, K1, K2, K3, K4, K5;
    MoAngularVariable phi1, phi2;
    MoElementaryJoint R1(KO, K1, phi1, xAxis), R2(K3, K4, phi2, xAxis);
    MoRigidLink rod1(K1, K2, MoVector(0, 0, -1)), rod2(K4, K5, MoVector(0, 0, -1));
    MoRigidLink offsetToSecondPendulum(KO, K3, MoVector(0, 1, 0));
    // the figure, as printed:
MoMapChain dependentChain;
dependentChain << R2 << rod2;

MoLinearVariable chordOffset;
MoChordPointPointQuadratic chord(K2,K5,chordOffset,
                                dependentChain) ;
    chord.closes_at(1.2);
MoExplicitConstraintSolver solver(chord,phi2,"solver") ;
MoMassElement Tip1 ( K2, 1 ) ;
MoMassElement Tip2 ( K5, 1 ) ;
MoMapChain PendulumSolved ; MoMapChain Pendulum ;
PendulumSolved << R1 << rod1 << Tip1
    << offsetToSecondPendulum << solver << Tip2 ;
Pendulum << R1 << rod1 << Tip1
    << offsetToSecondPendulum << R2 << rod2 << Tip2 ;
MoVariableList varsODE, varsDAE ;
varsODE << phi1 ; varsDAE << phi1 << phi2 ;
MoChordList constraintEquations ;
constraintEquations << chord ;
MoMechanicalSystemDAE mechSysDAE( varsDAE , Pendulum,
                                constraintEquations , KO , zAxis ) ;
MoMechanicalSystem mechSysODE(varsODE, PendulumSolved,
                                KO , zAxis) ;
    // the ODE system is the model of the closed-loops chapter in the default assembly mode +1
    FourBarParams other;
    other.assembly = 1;
    const FourBarModel ode(other);
    Eigen::VectorXd x(2);
    x << 0.3, -0.8;
    CHECK((mechSysODE.rhs(x, 0.0) - ode(x, 0.0)).norm() < 1e-13);
    // the DAE system is the model above
    const FourBarDaeModel dae;
    const PointJet<double> jet({{0.3, -0.2, 0.7}, {-0.8, 0.4, -1.1}, {0.25}});
    std::vector<double> f(3);
    mechSysDAE.residual(0.0, jet, f);
    const std::vector<double> ref = evaluate_residual(dae, 0.0, jet);
    for (int i = 0; i < 3; ++i) CHECK(std::abs(f[i] - ref[i]) < 1e-13);
    CHECK(mechSysDAE.positions() == 2);
    CHECK(mechSysDAE.constraints() == 1);
}
// <<Test the messages of a badly built DAE>>
#line 1293 "lit/dae.nw"
TEST_CASE("a badly built DAE formulation is refused with a message naming the fault", "[dae][errors]") {
    MoFrame K0("K0"), K1("K1"), K2("K2"), K3("K3"), K4("K4"), K5("K5"), stray("stray");
    MoAngularVariable phi1("phi1"), phi2("phi2");
    MoElementaryJoint R1(K0, K1, phi1, xAxis), R2(K3, K4, phi2, xAxis);
    MoRigidLink rod1(K1, K2, MoVector(0, 0, -1)), rod2(K4, K5, MoVector(0, 0, -1));
    MoRigidLink offset(K0, K3, MoVector(0, 1, 0));
    MoMassElement Tip1(K2, 1), Tip2(K5, 1);
    MoMapChain dep, chain;
    dep << R2 << rod2;
    chain << R1 << rod1 << Tip1 << offset << R2 << rod2 << Tip2;
    MoVariableList vars;
    vars << phi1 << phi2;
    MoLinearVariable gap("gap");
    MoChordPointPointQuadratic unset(K2, K5, gap, dep), good(K2, K5, gap, dep), lost(K2, stray, gap, dep);
    good.closes_at(1.2);
    lost.closes_at(1.2);
    MoChordList none, incomplete, twice, foreign;
    incomplete << unset;
    twice << good << good;
    foreign << lost;
    CHECK_THROWS_WITH(MoMechanicalSystemDAE(vars, chain, none, K0, zAxis), Contains("chord list is empty"));
    CHECK_THROWS_WITH(MoMechanicalSystemDAE(vars, chain, incomplete, K0, zAxis),
                      Contains("chord 1 (point-point chord): the chord has no length"));
    CHECK_THROWS_WITH(MoMechanicalSystemDAE(vars, chain, twice, K0, zAxis), Contains("over-constrains"));
    CHECK_THROWS_WITH(MoMechanicalSystemDAE(vars, chain, foreign, K0, zAxis),
                      Contains("chord multipliers") && Contains("stray"));
    MoChordList ok;
    ok << good;
    const MoMechanicalSystemDAE sys(vars, chain, ok, K0, zAxis);
    std::vector<double> f(3);
    CHECK_THROWS_WITH(sys.residual(0.0, PointJet<double>({{0.3, 0.0}, {0.2, 0.0, 0.0}, {1.0}}), f),
                      Contains("derivative 2 of variable 0"));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(sys.residual(0.0, PointJet<double>({{nan, 0.0, 0.0}, {0.2, 0.0, 0.0}, {1.0}}), f),
                      Contains("phi1") && Contains("not finite"));
}
// <<Test the underlying ODE of the four-bar against its hand-written form>>
#line 1228 "lit/dae.nw"
namespace {
template <class S> struct HandUnderlying { S a1, a2, lambda, g, gdot; };
template <class S> HandUnderlying<S> hand_underlying(const S& p1, const S& p2, const S& w1, const S& w2) {
    const S l1(1.0), l2(1.0), a(1.0), lc = S(1.2), m1(1.0), m2(1.0), grav = decimal<S>("9.81");
    const S s1 = sin(p1), c1 = cos(p1), s2 = sin(p2), c2 = cos(p2);
    const S dy = a + l2 * s2 - l1 * s1, dz = -(l2 * c2) + l1 * c1;
    const S ddy = l2 * w2 * c2 - l1 * w1 * c1, ddz = l2 * w2 * s2 - l1 * w1 * s1;
    const S G1 = dy * (-(l1 * c1)) + dz * (-(l1 * s1)), G2 = dy * (l2 * c2) + dz * (l2 * s2);
    const S gamma = ddy * ddy + ddz * ddz + dy * (-(l2 * w2 * w2 * s2) + l1 * w1 * w1 * s1) +
                    dz * (l2 * w2 * w2 * c2 - l1 * w1 * w1 * c1);
    const S M1 = m1 * l1 * l1, M2 = m2 * l2 * l2, f1 = -(m1 * grav * l1 * s1), f2 = -(m2 * grav * l2 * s2);
    // M a + G^T lambda = f, G a = -gamma:  a_k = (f_k - G_k lambda) / M_k
    const S lambda = (G1 * f1 / M1 + G2 * f2 / M2 + gamma) / (G1 * G1 / M1 + G2 * G2 / M2);
    return {(f1 - G1 * lambda) / M1, (f2 - G2 * lambda) / M2, lambda,
            (dy * dy + dz * dz - lc * lc) / S(2.0), dy * ddy + dz * ddz};
}
}  // namespace

TEST_CASE("the underlying ODE of the four-bar is its Lagrange equations with the hidden constraints",
          "[dae][underlying]") {
    const UnderlyingOde<FourBarDaeModel> ode{FourBarDaeModel{}};
    REQUIRE(ode.size() == 4);
    CHECK(ode.names() == std::vector<std::string>{"phi1", "phi2", "phi1_dot", "phi2_dot"});
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::Vector4d x(u(rng), u(rng), u(rng), u(rng));
        const HandUnderlying<double> ref = hand_underlying(x(0), x(1), x(2), x(3));
        const Eigen::VectorXd dx = ode(Eigen::VectorXd(x), 0.0);
        CHECK(dx(0) == x(2));
        CHECK(dx(1) == x(3));
        CHECK(std::abs(dx(2) - ref.a1) < 1e-12 * (1 + std::abs(ref.a1)));
        CHECK(std::abs(dx(3) - ref.a2) < 1e-12 * (1 + std::abs(ref.a2)));
        const Eigen::VectorXd lambda = ode.multipliers(Eigen::VectorXd(x), 0.0);
        CHECK(std::abs(lambda(0) - ref.lambda) < 1e-12 * (1 + std::abs(ref.lambda)));
        const Eigen::VectorXd inv = ode.invariants(Eigen::VectorXd(x), 0.0);
        CHECK(std::abs(inv(0) - ref.g) < 1e-14 * (1 + std::abs(ref.g)));
        CHECK(std::abs(inv(1) - ref.gdot) < 1e-13 * (1 + std::abs(ref.gdot)));
        
// <<Check the interval underlying ODE against the interval hand formulas>>
#line 1282 "lit/dae.nw"
const IVector X = x.cast<Interval>();
const HandUnderlying<Interval> iref = hand_underlying(X(0), X(1), X(2), X(3));
const IVector idx = ode(X, Interval(0.0));
CHECK(intersect(idx(2), iref.a1).has_value());
CHECK(intersect(idx(3), iref.a2).has_value());
CHECK(contains(idx(2), dx(2)));
CHECK(width(idx(2)) < 1e-11 * (1 + std::abs(ref.a1)));
CHECK(intersect(ode.multipliers(X, Interval(0.0))(0), iref.lambda).has_value());
#line 1267 "lit/dae.nw"
    }
}

TEST_CASE("the underlying ODE reports a locked four-bar", "[dae][underlying][bad-input]") {
    const UnderlyingOde<FourBarDaeModel> ode{FourBarDaeModel{}};
    // The tips coincide at phi1 = pi/6, phi2 = -pi/6 (sin phi1 - sin phi2 = 1, cos phi1 = cos phi2):
    // there d = 0, so G = 0 and K is singular.  A box around that point must be refused.
    const IVector x = (IVector(4) << pi_interval() / 6.0 + Interval(-0.1, 0.1), -pi_interval() / 6.0 + Interval(-0.1, 0.1),
                       Interval(0.0), Interval(0.0)).finished();
    CHECK_THROWS_WITH(ode(x, Interval(0.0)), Contains("planar four-bar (DAE)") && Contains("G loses rank"));
    CHECK_THROWS_WITH(ode(Eigen::VectorXd::Zero(3).eval(), 0.0), Contains("3 entries"));
}
