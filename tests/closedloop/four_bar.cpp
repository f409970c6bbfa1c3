// Tangled from lit/closedloop.nw by notangle; do not edit: edit lit/closedloop.nw and run make tangle.
#line 2194 "lit/closedloop.nw"
#include "../support/prelude.hpp"
#include "../support/four_bar_reference.hpp"
#include "verimob/models/four_bar.hpp"
using verimob::test::FourBarReference;

// <<Evaluate the four-bar's dependent angle in a workspace>>
#line 2206 "lit/closedloop.nw"
template <class t> struct DependentAngle { t q, qd, qdd, gap; };
template <class t>
DependentAngle<t> dependent_angle(const FourBarParams& p, const t& q, const t& qd, const t& qdd) {
    const FourBar<t> model(p);
    VectorX<t> Q(1), Qd(1), Qdd(1);
    Q << q; Qd << qd; Qdd << qdd;
    const Workspace<t> ws = model.system.kinematics(Q, Qd, Qdd);
    const auto& solver = *model.system.chain().elements()[4];          // R1 rod1 Tip1 offset solver Tip2
    const auto solved = solver.variables_solved();
    const auto& phi2 = ws[solved[0]];
    return {phi2.q, phi2.qd, phi2.qdd, ws[solved[1]].q};
}
// <<Test the closure and the assembly modes of the four-bar>>
#line 2221 "lit/closedloop.nw"
TEST_CASE("the paper's initial values close the four-bar; assembly mode -1 is the paper's", "[closedloop]") {
    const FourBarReference ref;
    const Big p1("0.523686971267079"), p2("0.763504826177631");
    const Big l = sqrt(ref.gap(p1, p2) + ref.coupler * ref.coupler);
    CHECK(std::abs((l - ref.coupler).to_double()) < 1e-14);
    FourBarParams p;
    const double phi2 = dependent_angle<double>(p, 0.523686971267079, 0.0, 0.0).q;
    CHECK(std::abs(phi2 - 0.763504826177631) < 2e-15);
    CHECK(std::abs(phi2 - ref.phi2(p1, 0.76).to_double()) < 1e-15);
    p.assembly = 1;
    const double other = dependent_angle<double>(p, 0.523686971267079, 0.0, 0.0).q;
    const double other_ref = ref.phi2(p1, other).to_double();
    CHECK(std::abs(std::remainder(other - other_ref, 2.0 * M_PI)) < 1e-14);
    CHECK(std::abs(std::remainder(other - phi2, 2.0 * M_PI)) > 1.0);   // a different closure
}
// <<Test the dependent angle and its rates against the reference>>
#line 2239 "lit/closedloop.nw"
TEST_CASE("the dependent angle and its rates agree with the 200-bit reference", "[closedloop]") {
    const FourBarReference ref;
    const FourBarParams p;
    for (const double q : {0.0, 0.523686971267079, 1.1, -0.7}) {
        const double qd = 1.3, qdd = -0.4;
        const auto D = ref.derivatives(Big(q), dependent_angle<double>(p, q, 0.0, 0.0).q);
        const Big rate = D.d1 * Big(qd), accel = D.d2 * Big(qd) * Big(qd) + D.d1 * Big(qdd);
        const auto s = dependent_angle<double>(p, q, qd, qdd);
        INFO("phi1 = " << q);
        CHECK(std::abs(s.q - D.p2.to_double()) < 1e-13);
        CHECK(std::abs(s.qd - rate.to_double()) < 1e-13 * (1.0 + std::abs(rate.to_double())));
        CHECK(std::abs(s.qdd - accel.to_double()) < 1e-13 * (1.0 + std::abs(accel.to_double())));
        const auto I = dependent_angle<Interval>(p, Interval(q), Interval(qd), Interval(qdd));
        CHECK(verimob::test::inside(D.p2, I.q.lower(), I.q.upper()));
        CHECK(verimob::test::inside(rate, I.qd.lower(), I.qd.upper()));
        CHECK(verimob::test::inside(accel, I.qdd.lower(), I.qdd.upper()));
        CHECK(I.gap.lower() <= 0.0);
        CHECK(I.gap.upper() >= 0.0);
        CHECK(width(I.q) < 1e-13);
    }
}
// <<Test the equations of motion of the four-bar against Lagrange's>>
#line 2271 "lit/closedloop.nw"
TEST_CASE("the four-bar's M and Q agree with Lagrange's equations in 200 bits", "[closedloop]") {
    const FourBarReference ref;
    const FourBarModel model;
    for (const auto& [q, qd] : {std::pair{0.523686971267079, 0.0}, {1.0, 2.0}, {-0.6, -1.5}, {0.2, 0.7}}) {
        Big M, Q;
        ref.equations(Big(q), Big(qd), dependent_angle<double>(FourBarParams{}, q, 0.0, 0.0).q, M, Q);
        Eigen::VectorXd x(1), xd(1);
        x << q; xd << qd;
        const Eigen::MatrixXd Md = model.mass_matrix(x);
        const Eigen::VectorXd Qd = model.generalized_forces(x, xd, 0.0);
        INFO("phi1 = " << q << ", phi1d = " << qd);
        CHECK(std::abs(Md(0, 0) - M.to_double()) < 1e-13 * M.to_double());
        CHECK(std::abs(Qd(0) - Q.to_double()) < 1e-12 * (1.0 + std::abs(Q.to_double())));
        const IMatrix Mi = model.mass_matrix<Interval>(x.cast<Interval>());
        const IVector Qi = model.generalized_forces<Interval>(x.cast<Interval>(), xd.cast<Interval>(), Interval(0.0));
        CHECK(verimob::test::inside(M, Mi(0, 0).lower(), Mi(0, 0).upper()));
        CHECK(verimob::test::inside(Q, Qi(0).lower(), Qi(0).upper()));
    }
}
