// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 2981 "lit/mechanics.nw"
#include <catch2/catch.hpp>
#include <random>
#include "verimob/mobile_names.hpp"
#include "../support/mechanics_reference.hpp"
using namespace verimob;
using verimob::test::Big;
using verimob::test::BMat;
using verimob::test::BVec;

namespace {
// <<Compare equations of motion with the Lagrange reference>>
#line 3002 "lit/mechanics.nw"
void compare(MechanicalSystem<double>& S, const verimob::test::LagrangeModel& ref, const Eigen::VectorXd& q,
             const Eigen::VectorXd& qd) {
    Eigen::MatrixXd M; Eigen::VectorXd Q;
    S.equations(q, qd, 0.0, M, Q);
    std::vector<Big> bq, bqd;
    for (int i = 0; i < q.size(); ++i) { bq.emplace_back(q(i)); bqd.emplace_back(qd(i)); }
    const auto r = verimob::test::reference_equations(ref, bq, bqd);
    INFO("q = " << q.transpose() << ", qd = " << qd.transpose());
    for (int i = 0; i < q.size(); ++i) {
        const double Qr = r.Q[i].to_double();
        CHECK(std::fabs(Q(i) - Qr) <= 1e-12 * std::max(1.0, std::fabs(Qr)));
        for (int j = 0; j < q.size(); ++j) {
            const double Mr = r.M[i][j].to_double();
            CHECK(std::fabs(M(i, j) - Mr) <= 1e-12 * std::max(1.0, std::fabs(Mr)));
        }
    }
}
BMat to_big(const Eigen::Matrix3d& A) {
    BMat B; for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) B[i][j] = Big(A(i, j)); return B;
}
BVec to_big(const Eigen::Vector3d& v) { return {Big(v(0)), Big(v(1)), Big(v(2))}; }
// <<Build the spatial rigid body on two revolute joints>>
#line 3026 "lit/mechanics.nw"
const Eigen::Vector3d link_a(0.3, -0.2, 0.5), axis_u(0.0, 0.6, 0.8), com_c(0.1, 0.2, -0.5);
Eigen::Matrix3d body_inertia() {
    Eigen::Matrix3d I;
    I << 0.9, 0.12, -0.07,  0.12, 0.6, 0.05,  -0.07, 0.05, 0.4;
    return I;
}
MechanicalSystem<double> spatial_body() {
    TMoFrame<double> K0, K1, K2, K3;
    TMoAngularVariable<double> q1, q2;
    TMoElementaryJoint<double> Rz(K0, K1, q1, zAxis);
    TMoRigidLink<double> arm(K1, K2, link_a);
    TMoMassElement<double> point(K2, 0.7);
    TMoElementaryJoint<double> Ru(K2, K3, q2, Vector3<double>(axis_u));
    TMoMassElement<double> body(K3, 2.3, com_c, body_inertia());
    TMoMapChain<double> chain; chain << Rz << arm << point << Ru << body;
    TMoVariableList<double> q; q << q1 << q2;
    return MechanicalSystem<double>(q, chain, K0, zAxis, 9.81);
}
verimob::test::LagrangeModel spatial_body_reference() {
    using namespace verimob::test;
    BMat zero; for (auto& row : zero) for (auto& e : row) e = Big(0.0);
    const BVec a = to_big(link_a), u = to_big(axis_u), c = to_big(com_c);
    auto R1 = [](const std::vector<Big>& q) { return brot(2, q[0]); };
    auto R3 = [u](const std::vector<Big>& q) { return bmul(brot(2, q[0]), brot(u, q[1])); };
    LagrangeModel m;
    m.g = Big("9.81");
    m.bodies.push_back({Big(0.7), zero, [=](const std::vector<Big>& q) { return bmul(R1(q), a); }, R1});
    m.bodies.push_back({Big(2.3), to_big(body_inertia()),
                        [=](const std::vector<Big>& q) { return badd(bmul(R1(q), a), bmul(R3(q), c)); }, R3});
    return m;
}
// <<Build the cart pendulum with spring and muscle>>
#line 3065 "lit/mechanics.nw"
constexpr double k_spring = 40.0, rest = 1.7, damping = 0.8, P_muscle = 3.0, T_muscle = 0.4, rod = 0.9;
const Eigen::Vector3d pend_c(0.05, 0.0, -0.1);
Eigen::Matrix3d pend_inertia() {
    Eigen::Matrix3d I;
    I << 0.05, 0.01, 0.0,  0.01, 0.04, -0.005,  0.0, -0.005, 0.03;   // principal moments satisfy the triangle inequality
    return I;
}
template <class t> MechanicalSystem<t> cart_pendulum() {
    TMoFrame<t> K0, KA, K1, K2, K3;
    TMoLinearVariable<t> s("s");
    TMoAngularVariable<t> theta("theta");
    TMoRigidLink<t> anchor(K0, KA, TMoVector<t>(0, -2, 0));
    TMoElementaryJoint<t> slide(K0, K1, s, yAxis);
    TMoMassElement<t> cart(K1, t(1.5));
    TMoSpringDamper<t> spring(KA, K1, t(k_spring), t(rest), t(damping));
    TMoElementaryJoint<t> hinge(K1, K2, theta, xAxis);
    TMoRigidLink<t> bar(K2, K3, TMoVector<t>(0, 0, -rod));
    TMoMassElement<t> bob(K3, t(0.8), TMoVector<t>(pend_c.cast<t>()), TMoMatrix<t>(pend_inertia().cast<t>()));
    TMoJointForce<t> muscle(theta, [](const t& q, const t&, const t&) { return P_muscle / (1.0 + T_muscle * q); });
    TMoMapChain<t> chain;
    chain << anchor << slide << cart << spring << hinge << bar << bob << muscle;
    TMoVariableList<t> q; q << s << theta;
    return MechanicalSystem<t>(q, chain, K0, zAxis, t(9.81));
}
verimob::test::LagrangeModel cart_pendulum_reference() {
    using namespace verimob::test;
    BMat eye; for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) eye[i][j] = Big(i == j ? 1.0 : 0.0);
    BMat zero; for (auto& row : zero) for (auto& e : row) e = Big(0.0);
    const BVec c = to_big(pend_c), bar{Big(0.0), Big(0.0), Big(-rod)};
    auto Rb = [](const std::vector<Big>& q) { return brot(0, q[1]); };
    LagrangeModel m;
    m.g = Big("9.81");
    m.bodies.push_back({Big(1.5), zero, [](const std::vector<Big>& q) { return BVec{Big(0.0), q[0], Big(0.0)}; },
                        [eye](const std::vector<Big>&) { return eye; }});
    m.bodies.push_back({Big(0.8), to_big(pend_inertia()), [=](const std::vector<Big>& q) {
                            return badd(BVec{Big(0.0), q[0], Big(0.0)}, bmul(Rb(q), badd(bar, c))); }, Rb});
    m.extra_potential = [](const std::vector<Big>& q) {
        const Big stretch = q[0] + Big(2.0) - Big(rest);
        return Big(0.5) * Big(k_spring) * stretch * stretch;
    };
    m.nonconservative = [](const std::vector<Big>& q, const std::vector<Big>& qd) {
        return std::vector<Big>{-Big(damping) * qd[0], Big(P_muscle) / (Big(1.0) + Big(T_muscle) * q[1])};
    };
    return m;
}
// <<Build a chain with a rotated link>>
#line 3149 "lit/mechanics.nw"
const Eigen::Vector3d tilt_l(0.2, 0.0, -0.6), tilt_c(0.0, 0.3, -0.2);
Eigen::Matrix3d rot_z(double a) {
    Eigen::Matrix3d R;
    R << std::cos(a), -std::sin(a), 0.0,  std::sin(a), std::cos(a), 0.0,  0.0, 0.0, 1.0;
    return R;
}
MechanicalSystem<double> tilted_chain() {
    TMoFrame<double> K0, K1, K2, K3;
    TMoAngularVariable<double> q1, q2;
    TMoElementaryJoint<double> Rx(K0, K1, q1, xAxis);
    TMoRigidLink<double> link(K1, K2, tilt_l, rot_z(0.5));
    TMoElementaryJoint<double> Ry(K2, K3, q2, yAxis);
    TMoMassElement<double> body(K3, 1.7, tilt_c, body_inertia());
    TMoMapChain<double> chain; chain << Rx << link << Ry << body;
    TMoVariableList<double> q; q << q1 << q2;
    return MechanicalSystem<double>(q, chain, K0, zAxis, 9.81);
}
verimob::test::LagrangeModel tilted_chain_reference() {
    using namespace verimob::test;
    const BMat Rl = to_big(rot_z(0.5));            // the same doubles as the model's
    const BVec l = to_big(tilt_l), c = to_big(tilt_c);
    auto R3 = [Rl](const std::vector<Big>& q) { return bmul(bmul(brot(0, q[0]), Rl), brot(1, q[1])); };
    LagrangeModel m;
    m.g = Big("9.81");
    m.bodies.push_back({Big(1.7), to_big(body_inertia()),
                        [=](const std::vector<Big>& q) { return badd(bmul(brot(0, q[0]), l), bmul(R3(q), c)); }, R3});
    return m;
}
#line 2995 "lit/mechanics.nw"
}  // namespace

// <<Test the spatial body and the cart pendulum against Lagrange's equations>>
#line 3113 "lit/mechanics.nw"
TEST_CASE("spatial rigid body on revolute joints about z and a general axis", "[mechanics][spatial]") {
    auto S = spatial_body();
    const auto ref = spatial_body_reference();
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-3.0, 3.0);
    for (int trial = 0; trial < 40; ++trial) {
        Eigen::VectorXd q(2), qd(2);
        q << angle(rng), angle(rng); qd << rate(rng), rate(rng);
        compare(S, ref, q, qd);
    }
}

TEST_CASE("prismatic-revolute cart pendulum with spring-damper and muscle force", "[mechanics][spatial][forces]") {
    auto S = cart_pendulum<double>();
    const auto ref = cart_pendulum_reference();
    std::mt19937_64 rng(32);
    std::uniform_real_distribution<double> pos(-1.0, 1.5), angle(-1.5, 1.5), rate(-3.0, 3.0);
    for (int trial = 0; trial < 40; ++trial) {
        Eigen::VectorXd q(2), qd(2);
        q << pos(rng), angle(rng); qd << rate(rng), rate(rng);
        compare(S, ref, q, qd);
    }
    auto SI = cart_pendulum<Interval>();
    CHECK(SI.dof() == 2);                    // the same model in intervals
    Eigen::VectorXd x(4); x << 0.3, 0.2, -0.5, 1.0;
    CHECK(contains(SI.rhs(x.cast<Interval>(), Interval(0.0)), S.rhs(x, 0.0)));
}
// <<Test the chain with a rotated link against Lagrange's equations>>
#line 3180 "lit/mechanics.nw"
TEST_CASE("a rigid link with a constant rotation, and a joint about a turned y axis", "[mechanics][spatial]") {
    auto S = tilted_chain();
    const auto ref = tilted_chain_reference();
    std::mt19937_64 rng(33);
    std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-3.0, 3.0);
    for (int trial = 0; trial < 40; ++trial) {
        Eigen::VectorXd q(2), qd(2);
        q << angle(rng), angle(rng); qd << rate(rng), rate(rng);
        compare(S, ref, q, qd);
    }
    TMoFrame<double> A, B;
    Eigen::Matrix3d skew = rot_z(0.5); skew(0, 1) += 1e-3;
    CHECK_THROWS_WITH(TMoRigidLink<double>(A, B, tilt_l, skew), Catch::Matchers::Contains("not orthonormal"));
}
