// Tangled from lit/closedloop.nw by notangle; do not edit: edit lit/closedloop.nw and run make tangle.
#line 2545 "lit/closedloop.nw"
#include "../support/prelude.hpp"
#include "../support/spatial_four_bar_reference.hpp"
#include "verimob/models/spatial_four_bar.hpp"
using verimob::test::SpatialFourBarReference;

// <<Test the spatial four-bar against Lagrange's equations in 200 bits>>
#line 2555 "lit/closedloop.nw"
TEST_CASE("the spatial four-bar's M and F agree with Lagrange's equations in 200 bits", "[closedloop][spatial]") {
    const SpatialFourBarReference ref;
    const auto L = verimob::test::reference_equations(ref.model(), {Big("0.5")}, {Big(1.0)});
    const SpatialFourBarParams p;
    Eigen::VectorXd q(1), qd(1);
    q << 0.5; qd << 1.0;
    Eigen::MatrixXd M; Eigen::VectorXd F;
    spatial_four_bar<double>(p).equations(q, qd, 0.0, M, F);
    CHECK(std::abs(M(0, 0) - L.M[0][0].to_double()) < 1e-12);
    CHECK(std::abs(F(0) - L.Q[0].to_double()) < 1e-11);
    for (const auto method : {NonlinearMethod::Krawczyk, NonlinearMethod::NewtonGaussSeidel}) {
        SpatialFourBarParams pi = p;
        pi.method = method;
        IMatrix Mi; IVector Fi;
        IVector qi(1), qdi(1);
        qi << Interval("0.5"); qdi << Interval(1.0);
        spatial_four_bar<Interval>(pi).equations(qi, qdi, Interval(0.0), Mi, Fi);
        INFO(to_string(method) << ": M = " << Mi(0, 0) << ", F = " << Fi(0));
        CHECK(verimob::test::inside(L.M[0][0], Mi(0, 0).lower(), Mi(0, 0).upper()));
        CHECK(verimob::test::inside(L.Q[0], Fi(0).lower(), Fi(0).upper()));
        CHECK(width(Fi(0)) < 1e-9);
    }
}
// <<Test the closure of the spatial four-bar in 200 bits>>
#line 2581 "lit/closedloop.nw"
TEST_CASE("the implicit solver's proved closure contains the 200-bit closure", "[closedloop][spatial]") {
    const SpatialFourBarReference ref;
    const auto th = ref.close(Big("0.5"));
    const auto S = spatial_four_bar<Interval>(SpatialFourBarParams{});
    IVector q(1), zero(1);
    q << Interval("0.5"); zero << Interval(0.0);
    const Workspace<Interval> ws = S.kinematics(q, zero, zero);
    const auto solved = S.chain().elements()[4]->variables_solved();
    SpatialFourBarReference::Angles at_mid;
    for (int i = 0; i < 6; ++i) {
        const Interval x = ws[solved[static_cast<std::size_t>(i)]].q;
        CHECK(verimob::test::inside(th[static_cast<std::size_t>(i)], x.lower(), x.upper()));
        CHECK(width(x) < 1e-12);
        at_mid[static_cast<std::size_t>(i)] = Big(mid(x));
    }
    for (const Big& g : ref.closure(Big("0.5"), at_mid)) CHECK(std::abs(g.to_double()) < 1e-14);
    IMatrix M; IVector F;                                       // beta' in [0.99, 1.01] contains the ends' forces
    S.equations(q, IVector::Constant(1, Interval("[0.99, 1.01]")), Interval(0.0), M, F);
    for (const char* v : {"0.99", "1.01"}) {
        const auto L = verimob::test::reference_equations(ref.model(), {Big("0.5")}, {Big(v)});
        CHECK(verimob::test::inside(L.Q[0], F(0).lower(), F(0).upper()));
    }
    Eigen::VectorXd qd(1), q0(1), z(1);
    q0 << 0.5; z << 0.0;
    CHECK_THROWS_WITH(spatial_four_bar<double>(SpatialFourBarParams{}).mass_matrix((q0.array() + 3.0).matrix()),
                      Contains("core") && (Contains("does not converge") || Contains("lock-up")));
}
