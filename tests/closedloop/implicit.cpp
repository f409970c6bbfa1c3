// Tangled from lit/closedloop.nw by notangle; do not edit: edit lit/closedloop.nw and run make tangle.
#line 2303 "lit/closedloop.nw"
#include "../support/prelude.hpp"
#include "../support/four_bar_reference.hpp"
#include "verimob/models/four_bar.hpp"
using verimob::test::FourBarReference;

// <<Build the planar four-bar with the implicit solver>>
#line 2313 "lit/closedloop.nw"
template <class t>
MechanicalSystem<t> implicit_four_bar(double start, NonlinearMethod method = NonlinearMethod::Krawczyk,
                                      double coupler = 1.2) {
    TMoFrame<t> K0("K0"), K1("K1"), K2("K2"), K3("K3"), K4("K4"), K5("K5");
    TMoAngularVariable<t> phi1("phi1"), phi2("phi2");
    TMoElementaryJoint<t> R1(K0, K1, phi1, xAxis), R2(K3, K4, phi2, xAxis);
    TMoRigidLink<t> rod1(K1, K2, TMoVector<t>(t(0.0), t(0.0), t(-1.0)));
    TMoRigidLink<t> rod2(K4, K5, TMoVector<t>(t(0.0), t(0.0), t(-1.0)));
    TMoRigidLink<t> offset(K0, K3, TMoVector<t>(t(0.0), t(1.0), t(0.0)));
    TMoMapChain<t> dChain;
    dChain << R2 << rod2;
    TMoLinearVariable<t> gap("gap");
    TMoChordPointPointQuadratic<t> chord(K2, K5, gap, TMoMapChain<t>());
    chord.closes_at(param_cast<t>(coupler == 1.2 ? Interval("1.2") : Interval(coupler)));
    TMoChordList<t> core;
    core << chord;
    TMoVariableList<t> dependents;
    dependents << phi2;
    TMoImplicitConstraintSolver<t> solver(core, dependents, dChain, {start}, method, "solver");
    TMoMassElement<t> Tip1(K2, t(1.0)), Tip2(K5, t(1.0));
    TMoMapChain<t> chain;
    chain << R1 << rod1 << Tip1 << offset << solver << Tip2;
    TMoVariableList<t> q;
    q << phi1;
    return TMoMechanicalSystem<t>(q, chain, K0, zAxis, param_cast<t>(Interval("9.81")));
}
// <<Test the implicit solver on the planar four-bar>>
#line 2342 "lit/closedloop.nw"
TEST_CASE("the implicit solver closes the planar four-bar as Lagrange's equations say", "[closedloop][implicit]") {
    const FourBarReference ref;
    for (const auto method : {NonlinearMethod::Krawczyk, NonlinearMethod::NewtonGaussSeidel}) {
        const auto S = implicit_four_bar<double>(0.76, method);
        const auto SI = implicit_four_bar<Interval>(0.76, method);
        for (const auto& [q, qd] : {std::pair{0.523686971267079, 0.0}, {1.0, 2.0}, {-0.6, -1.5}}) {
            Big M, Q;
            const Big p2 = ref.phi2(Big(q), 0.76);
            ref.equations(Big(q), Big(qd), p2.to_double(), M, Q);
            Eigen::VectorXd x(1), xd(1);
            x << q; xd << qd;
            Eigen::MatrixXd Md; Eigen::VectorXd Qd;
            S.equations(x, xd, 0.0, Md, Qd);
            INFO(to_string(method) << ", phi1 = " << q);
            CHECK(std::abs(Md(0, 0) - M.to_double()) < 1e-12 * M.to_double());
            CHECK(std::abs(Qd(0) - Q.to_double()) < 1e-11 * (1.0 + std::abs(Q.to_double())));
            IMatrix Mi; IVector Qi;
            SI.equations(x.cast<Interval>(), xd.cast<Interval>(), Interval(0.0), Mi, Qi);
            CHECK(verimob::test::inside(M, Mi(0, 0).lower(), Mi(0, 0).upper()));
            CHECK(verimob::test::inside(Q, Qi(0).lower(), Qi(0).upper()));
            CHECK(width(Qi(0)) < 1e-8);
            const IVector qi = x.cast<Interval>(), zero = IVector::Constant(1, Interval(0.0));
            const Workspace<Interval> ws = SI.kinematics(qi, zero, zero);
            const Interval phi2 = ws[SI.chain().elements()[4]->variables_solved()[0]].q;
            CHECK(verimob::test::inside(p2, phi2.lower(), phi2.upper()));
            CHECK(width(phi2) < 1e-12);
        }
    }
}

TEST_CASE("the implicit solver keeps the assembly of its start and refuses an open loop", "[closedloop][implicit]") {
    const FourBarReference ref;
    const double q = 0.523686971267079;
    Eigen::VectorXd x(1), zero(1);
    x << q; zero << 0.0;
    const auto other = implicit_four_bar<double>(-1.8);
    const double phi2 = other.kinematics(x, zero, zero)[other.chain().elements()[4]->variables_solved()[0]].q;
    CHECK(std::abs(phi2 - ref.phi2(Big(q), -1.8).to_double()) < 1e-14);
    CHECK(std::abs(phi2 - 0.763504826177631) > 1.0);
    CHECK_THROWS_WITH(implicit_four_bar<double>(0.76, NonlinearMethod::Krawczyk, 2.5).mass_matrix(x),
                      Contains("does not converge") || Contains("lock-up"));
    CHECK_THROWS_WITH(implicit_four_bar<F<double>>(0.76).mass_matrix(x.cast<F<double>>()),
                      Contains("double and in intervals only"));
}
// <<Test the implicit solver on the planar four-bar>>
#line 2393 "lit/closedloop.nw"
TEST_CASE("a badly set up implicit solver is refused with a message", "[closedloop][implicit][errors]") {
    MoFrame K2, K3, K4, K5;
    MoAngularVariable phi2("phi2"), other("other");
    MoElementaryJoint R2(K3, K4, phi2, xAxis);
    MoRigidLink rod2(K4, K5, MoVector(0, 0, -1));
    MoMapChain dChain;
    dChain << R2 << rod2;
    MoLinearVariable gap;
    MoChordPointPointQuadratic chord(K2, K5, gap, MoMapChain());
    chord.closes_at(1.2);
    MoChordList one, two;
    one << chord;
    two << chord << chord;
    MoVariableList deps, not_driven, wrong;
    deps << phi2; not_driven << other; wrong << phi2 << other;
    CHECK_NOTHROW(MoImplicitConstraintSolver(one, deps, dChain, {0.7}));
    CHECK_THROWS_WITH(MoImplicitConstraintSolver(one, not_driven, dChain), Contains("which is not among the dependent"));
    CHECK_THROWS_WITH(MoImplicitConstraintSolver(two, deps, dChain), Contains("2 conditions for 1 dependent"));
    CHECK_THROWS_WITH(MoImplicitConstraintSolver(one, deps, dChain, {0.7, 0.1}), Contains("the start has 2 entries"));
    MoMapChain links_only;
    links_only << rod2;
    CHECK_THROWS_WITH(MoImplicitConstraintSolver(one, deps, links_only), Contains("does not drive variable 'phi2'"));
}
