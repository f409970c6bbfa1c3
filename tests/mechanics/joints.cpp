// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 3208 "lit/mechanics.nw"
#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include "verimob/ad.hpp"
#include "verimob/taylor_model.hpp"
#include "verimob/mobile_names.hpp"
#include "../support/mechanics_reference.hpp"
using namespace verimob;
using verimob::test::Big;
using verimob::test::BMat;
using verimob::test::BVec;
using Catch::Matchers::Contains;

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
// <<Build an arm loaded by two point forces>>
#line 3240 "lit/mechanics.nw"
const Eigen::Vector3d arm_l1(0.2, 0.1, -0.7), arm_l2(0.0, 0.4, -0.3), arm_u(0.6, 0.0, 0.8), arm_c(0.0, 0.1, -0.2);
const Eigen::Vector3d tip_F(1.5, -0.7, 2.0), tip_N(0.3, 0.2, -0.4), elbow_F(-0.8, 0.5, 0.0);
Eigen::Matrix3d arm_inertia() {
    Eigen::Matrix3d I;
    I << 0.3, 0.02, -0.01,  0.02, 0.25, 0.03,  -0.01, 0.03, 0.2;
    return I;
}
template <class t> MechanicalSystem<t> loaded_arm() {
    TMoFrame<t> K0, K1, K2, K3, K4;
    TMoAngularVariable<t> q1("q1"), q2("q2");
    TMoElementaryJoint<t> Rx(K0, K1, q1, xAxis);
    TMoRigidLink<t> upper(K1, K2, TMoVector<t>(arm_l1.cast<t>()));
    TMoMassElement<t> body(K2, t(1.3), TMoVector<t>(arm_c.cast<t>()), TMoMatrix<t>(arm_inertia().cast<t>()));
    TMoElementaryJoint<t> Ru(K2, K3, q2, TMoVector<t>(arm_u.cast<t>()));
    TMoRigidLink<t> lower(K3, K4, TMoVector<t>(arm_l2.cast<t>()));
    TMoMassElement<t> tip(K4, t(0.9));
    TMoPointForce<t> load(K4, TMoVector<t>(tip_F.cast<t>()), TMoVector<t>(tip_N.cast<t>()));
    TMoPointForce<t> push(K2, TMoVector<t>(elbow_F.cast<t>()));
    TMoMapChain<t> chain;
    chain << Rx << upper << body << push << Ru << lower << tip << load;
    TMoVariableList<t> q; q << q1 << q2;
    return MechanicalSystem<t>(q, chain, K0, zAxis, t(9.81));
}
verimob::test::LagrangeModel loaded_arm_reference() {
    using namespace verimob::test;
    BMat zero; for (auto& row : zero) for (auto& e : row) e = Big(0.0);
    const BVec l1 = to_big(arm_l1), l2 = to_big(arm_l2), u = to_big(arm_u), c = to_big(arm_c);
    auto R1 = [](const std::vector<Big>& q) { return brot(0, q[0]); };
    auto R3 = [u](const std::vector<Big>& q) { return bmul(brot(0, q[0]), brot(u, q[1])); };
    auto p2 = [=](const std::vector<Big>& q) { return bmul(R1(q), l1); };
    auto p4 = [=](const std::vector<Big>& q) { return badd(p2(q), bmul(R3(q), l2)); };
    LagrangeModel m;
    m.g = Big("9.81");
    m.bodies.push_back({Big(1.3), to_big(arm_inertia()),
                        [=](const std::vector<Big>& q) { return badd(p2(q), bmul(R1(q), c)); }, R1});
    m.bodies.push_back({Big(0.9), zero, p4, R3});
    m.point_forces.push_back({to_big(tip_F), to_big(tip_N), p4, R3});
    m.point_forces.push_back({to_big(elbow_F), BVec{Big(0.0), Big(0.0), Big(0.0)}, p2, R1});
    return m;
}
// <<Build a spatial chain with a spherical and a double-revolute joint>>
#line 3323 "lit/mechanics.nw"
const Eigen::Vector3d sj_c1(0.05, -0.1, -0.4), sj_l(0.1, -0.2, -0.8), sj_u1(0.0, 0.6, 0.8),
    sj_d(0.3, 0.0, -0.1), sj_c3(0.0, 0.2, -0.3), sj_F(0.4, -0.3, 1.2);
Eigen::Matrix3d sj_inertia(double s) {
    Eigen::Matrix3d I;
    I << 0.9, 0.12, -0.07,  0.12, 0.6, 0.05,  -0.07, 0.05, 0.4;
    return s * I;
}
template <class t> MechanicalSystem<t> spherical_chain() {
    TMoFrame<t> K0("K0"), K1("K1"), K2("K2"), K3("K3");
    TMoAngularVariable<t> a, b, c, q4, q5;
    auto v = [](const Eigen::Vector3d& x) { return TMoVector<t>(x.cast<t>()); };
    TMoSphericalJoint<t> S1(K0, K1, a, b, c);
    TMoMassElement<t> body1(K1, t(1.8), v(sj_c1), TMoMatrix<t>(sj_inertia(1.0).cast<t>()));
    TMoRigidLink<t> link(K1, K2, v(sj_l));
    TMoMassElement<t> point(K2, t(0.6));
    TMoDoubleRevoluteJoint<t> D1(K2, K3, q4, v(sj_u1), q5, xAxis, v(sj_d));
    TMoMassElement<t> body3(K3, t(1.1), v(sj_c3), TMoMatrix<t>(sj_inertia(0.5).cast<t>()));
    TMoPointForce<t> load(K3, v(sj_F));
    S1.named("S1"); D1.named("D1");
    TMoMapChain<t> chain;
    chain << S1 << body1 << link << point << D1 << body3 << load;
    TMoVariableList<t> q; q << a << b << c << q4 << q5;
    return MechanicalSystem<t>(q, chain, K0, zAxis);
}
// <<Write the spatial chain's reference by explicit rotations>>
#line 3350 "lit/mechanics.nw"
verimob::test::LagrangeModel spherical_chain_reference() {
    using namespace verimob::test;
    BMat zero; for (auto& row : zero) for (auto& e : row) e = Big(0.0);
    const BVec c1 = to_big(sj_c1), l = to_big(sj_l), u1 = to_big(sj_u1), d = to_big(sj_d), c3 = to_big(sj_c3);
    auto R1 = [](const std::vector<Big>& q) { return bmul(bmul(brot(0, q[0]), brot(1, q[1])), brot(2, q[2])); };
    auto RA = [=](const std::vector<Big>& q) { return bmul(R1(q), brot(u1, q[3])); };
    auto R3 = [=](const std::vector<Big>& q) { return bmul(RA(q), brot(0, q[4])); };
    auto p2 = [=](const std::vector<Big>& q) { return bmul(R1(q), l); };
    auto p3 = [=](const std::vector<Big>& q) { return badd(p2(q), bmul(RA(q), d)); };
    LagrangeModel m;
    m.g = Big("9.81");
    m.bodies.push_back({Big(1.8), to_big(sj_inertia(1.0)),
                        [=](const std::vector<Big>& q) { return bmul(R1(q), c1); }, R1});
    m.bodies.push_back({Big(0.6), zero, p2, R1});
    m.bodies.push_back({Big(1.1), to_big(sj_inertia(0.5)),
                        [=](const std::vector<Big>& q) { return badd(p3(q), bmul(R3(q), c3)); }, R3});
    m.point_forces.push_back({to_big(sj_F), BVec{Big(0.0), Big(0.0), Big(0.0)}, p3, R3});
    return m;
}
// <<Build a body on a spherical joint with the sequence z, x, z>>
#line 3372 "lit/mechanics.nw"
MechanicalSystem<double> euler_body() {
    MoFrame K0, K1;
    MoAngularVariable a("a"), b("b"), c("c");
    MoSphericalJoint S(K0, K1, a, b, c, zAxis, xAxis, zAxis);
    MoMassElement body(K1, 2.0, MoVector(sj_c1), sj_inertia(1.0));
    MoMapChain chain; chain << S << body;
    MoVariableList q; q << a << b << c;
    return MoMechanicalSystem(q, chain, K0, zAxis);
}
verimob::test::LagrangeModel euler_body_reference() {
    using namespace verimob::test;
    const BVec c1 = to_big(sj_c1);
    auto R = [](const std::vector<Big>& q) { return bmul(bmul(brot(2, q[0]), brot(0, q[1])), brot(2, q[2])); };
    LagrangeModel m;
    m.g = Big("9.81");
    m.bodies.push_back({Big(2.0), to_big(sj_inertia(1.0)),
                        [=](const std::vector<Big>& q) { return bmul(R(q), c1); }, R});
    return m;
}
// <<Solve and compare in 200 bits for the interval tests>>
#line 3433 "lit/mechanics.nw"
constexpr double reference_margin = 1e-16;
bool encloses(const Interval& x, const Big& ref) {
    const double m = reference_margin * (1.0 + std::fabs(ref.to_double()));
    return verimob::test::inside(ref, x.lower() - m, x.upper() + m);
}
std::vector<Big> big_solve(std::vector<std::vector<Big>> M, std::vector<Big> b) {     // Gauss, M s.p.d.
    const std::size_t n = b.size();
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t i = k + 1; i < n; ++i) {
            const Big f = M[i][k] / M[k][k];
            for (std::size_t j = k; j < n; ++j) M[i][j] = M[i][j] - f * M[k][j];
            b[i] = b[i] - f * b[k];
        }
    std::vector<Big> x(n, Big(0.0));
    for (std::size_t i = n; i-- > 0;) {
        Big s = b[i];
        for (std::size_t j = i + 1; j < n; ++j) s = s - M[i][j] * x[j];
        x[i] = s / M[i][i];
    }
    return x;
}
std::vector<Big> big_vector(const Eigen::VectorXd& v) {
    std::vector<Big> r;
    for (int i = 0; i < v.size(); ++i) r.emplace_back(v(i));
    return r;
}
// <<Make a model family of the spatial chain>>
#line 3501 "lit/mechanics.nw"
struct SphericalChainParams {};
template <class t> struct SphericalChainModel {
    explicit SphericalChainModel(const SphericalChainParams&) : system(spherical_chain<t>()) {}
    const MechanicalSystem<t> system;
};
using SphericalFamily = ModelFamily<SphericalChainModel, SphericalChainParams>;
Eigen::VectorXd rk4(const SphericalFamily& f, Eigen::VectorXd x, double t_end, int steps) {
    const double h = t_end / steps;
    for (int i = 0; i < steps; ++i) {
        const Eigen::VectorXd k1 = f(x, 0.0), k2 = f(Eigen::VectorXd(x + 0.5 * h * k1), 0.0);
        const Eigen::VectorXd k3 = f(Eigen::VectorXd(x + 0.5 * h * k2), 0.0), k4 = f(Eigen::VectorXd(x + h * k3), 0.0);
        x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return x;
}
#line 3229 "lit/mechanics.nw"
}  // namespace

// <<Test point forces against Lagrange's equations>>
#line 3283 "lit/mechanics.nw"
TEST_CASE("point forces and moments give the generalised force J^T F + Omega^T N", "[mechanics][joints][forces]") {
    auto S = loaded_arm<double>();
    const auto ref = loaded_arm_reference();
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-3.0, 3.0);
    for (int trial = 0; trial < 30; ++trial) {
        Eigen::VectorXd q(2), qd(2);
        q << angle(rng), angle(rng); qd << rate(rng), rate(rng);
        compare(S, ref, q, qd);
    }
    const auto SI = loaded_arm<Interval>();
    Eigen::VectorXd x(4); x << 0.4, -1.1, 0.7, -0.2;
    CHECK(contains(SI.rhs(x.cast<Interval>(), Interval(0.0)), S.rhs(x, 0.0)));
}

TEST_CASE("point forces refuse non-finite data, naming the frame", "[mechanics][joints][errors]") {
    const double qnan = std::numeric_limits<double>::quiet_NaN(), infty = std::numeric_limits<double>::infinity();
    TMoFrame<double> K("K");
    CHECK_THROWS_WITH(TMoPointForce<double>(K, TMoVector<double>(0, qnan, 0)), Contains("force") && Contains("'K'"));
    CHECK_THROWS_WITH(TMoPointForce<double>(K, TMoVector<double>(0, 0, 1), TMoVector<double>(infty, 0, 0)),
                      Contains("moment") && Contains("finite"));
    CHECK_THROWS_AS(TMoPointForce<Interval>(TMoFrame<Interval>(), TMoVector<Interval>(Interval(0.0, infty), 0, 0)),
                    MechanicsError);
}
// <<Test the spherical and double-revolute joints against Lagrange's equations>>
#line 3399 "lit/mechanics.nw"
TEST_CASE("spherical and double-revolute joints: M and Q agree with Lagrange", "[mechanics][joints]") {
    auto S = spherical_chain<double>();
    const auto ref = spherical_chain_reference();
    std::mt19937_64 rng(43);
    std::uniform_real_distribution<double> angle(-3.1, 3.1), tilt(-1.2, 1.2), rate(-2.0, 2.0);
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd q(5), qd(5);
        q << angle(rng), tilt(rng), angle(rng), angle(rng), angle(rng);
        for (int i = 0; i < 5; ++i) qd(i) = rate(rng);
        compare(S, ref, q, qd);
    }
    CHECK(S.variables()[0].name() == "S1.q1");
    CHECK(S.variables()[4].name() == "D1.q2");
    CHECK(S.frame_named("S1.K2").name() == "S1.K2");
    auto E = euler_body();
    const auto eref = euler_body_reference();
    std::uniform_real_distribution<double> nutation(0.3, 2.8);
    for (int trial = 0; trial < 10; ++trial) {
        Eigen::VectorXd q(3), qd(3);
        q << angle(rng), nutation(rng), angle(rng); qd << rate(rng), rate(rng), rate(rng);
        compare(E, eref, q, qd);
    }
}
// <<Test the spherical and double-revolute joints in intervals>>
#line 3462 "lit/mechanics.nw"
TEST_CASE("spherical and double-revolute joints in intervals contain the 200-bit reference",
          "[mechanics][joints][interval]") {
    const auto SI = spherical_chain<Interval>();
    const auto S = spherical_chain<double>();
    const auto ref = spherical_chain_reference();
    std::mt19937_64 rng(44);
    std::uniform_real_distribution<double> angle(-3.1, 3.1), tilt(-1.2, 1.2), rate(-2.0, 2.0);
    for (int trial = 0; trial < 6; ++trial) {
        Eigen::VectorXd q(5), qd(5);
        q << angle(rng), tilt(rng), angle(rng), angle(rng), angle(rng);
        for (int i = 0; i < 5; ++i) qd(i) = rate(rng);
        IMatrix M; IVector Q;
        SI.equations(IVector(q.cast<Interval>()), IVector(qd.cast<Interval>()), Interval(0.0), M, Q);
        const auto r = verimob::test::reference_equations(ref, big_vector(q), big_vector(qd));
        const std::vector<Big> qdd = big_solve(r.M, r.Q);
        const IVector acc = SI.accelerations(IVector(q.cast<Interval>()), IVector(qd.cast<Interval>()), Interval(0.0));
        INFO("q = " << q.transpose() << ", qd = " << qd.transpose());
        for (int i = 0; i < 5; ++i) {
            CHECK(encloses(Q(i), r.Q[i]));
            CHECK(encloses(acc(i), qdd[i]));
            for (int j = 0; j < 5; ++j) CHECK(encloses(M(i, j), r.M[i][j]));
        }
        Eigen::VectorXd x(10); x << q, qd;
        CHECK(contains(SI.rhs(x.cast<Interval>(), Interval(0.0)), S.rhs(x, 0.0)));
    }
}
// <<Test the spherical and double-revolute joints in the AD types>>
#line 3519 "lit/mechanics.nw"
TEST_CASE("spherical and double-revolute joints in F<double>, T<double> and T<Interval>", "[mechanics][joints][ad]") {
    const SphericalFamily family;
    Eigen::VectorXd x(10); x << 0.7, -0.5, 2.1, -1.3, 0.4, 0.8, -0.6, 0.3, 1.1, -0.9;
    auto f = [&](const auto& v) { using U = typename std::decay_t<decltype(v)>::Scalar; return family(v, U(0.0)); };
    const auto [value, J] = value_and_jacobian(f, x);
    CHECK(value == family(x, 0.0));
    const double h = 1e-6;
    for (int j = 0; j < 10; ++j) {
        Eigen::VectorXd xp = x, xm = x;
        xp(j) += h; xm(j) -= h;
        const Eigen::VectorXd dq = (family(xp, 0.0) - family(xm, 0.0)) / (2 * h);
        for (int i = 0; i < 10; ++i) CHECK(std::fabs(J(i, j) - dq(i)) <= 1e-7 * std::max(1.0, std::fabs(dq(i))));
    }
    const int K = 16;
    const auto cd = taylor_coefficients(family, x, 0.0, K);
    const auto ci = taylor_coefficients(family, IVector(x.cast<Interval>()), Interval(0.0), K);
    for (int k = 0; k <= K; ++k)
        for (int i = 0; i < 10; ++i) CHECK(contains(ci[k](i), cd[k](i)));
    const double step = 0.02;
    Eigen::VectorXd series = Eigen::VectorXd::Zero(10);
    for (int k = K; k >= 0; --k) series = series * step + cd[k];
    const Eigen::VectorXd ref = rk4(family, x, step, 200);
    for (int i = 0; i < 10; ++i) CHECK(std::fabs(series(i) - ref(i)) <= 1e-9 * std::max(1.0, std::fabs(ref(i))));
}

TEST_CASE("spherical and double-revolute joints on Taylor models enclose the 200-bit accelerations",
          "[mechanics][joints][taylormodel]") {
    const SphericalFamily family;
    const auto ref = spherical_chain_reference();
    Eigen::VectorXd x(10); x << 0.7, -0.5, 2.1, -1.3, 0.4, 0.8, -0.6, 0.3, 1.1, -0.9;
    const Interval alpha(0.69, 0.71);
    VectorX<TaylorModel> xt(10);
    for (int i = 0; i < 10; ++i) xt(i) = i == 0 ? TaylorModel::variable(6, 1, 0, alpha) : TaylorModel(x(i));
    const VectorX<TaylorModel> dx = family(xt, TaylorModel(0.0));
    for (double s : {-1.0, -0.4, 0.0, 0.5, 1.0}) {
        std::vector<Big> q = big_vector(x.head(5)), qd = big_vector(x.tail(5));
        q[0] = Big(mid(alpha)) + Big(rad(alpha)) * Big(s);
        const auto r = verimob::test::reference_equations(ref, q, qd);
        const std::vector<Big> qdd = big_solve(r.M, r.Q);
        for (int i = 0; i < 5; ++i) {
            const Interval v = evaluate(dx(5 + i), {Interval(s)});
            INFO("acceleration " << i << " at s = " << s << ": " << v);
            CHECK(encloses(v, qdd[static_cast<std::size_t>(i)]));
        }
    }
}
// <<Test bad spherical and double-revolute joints>>
#line 3574 "lit/mechanics.nw"
TEST_CASE("spherical and double-revolute joints: bad joints and chains are refused, naming the joint",
          "[mechanics][joints][errors]") {
    MoFrame K0("K0"), K1("K1"), K2("K2"), K9("K9");
    MoAngularVariable a("a"), b("b"), c("c"), p("p"), q("q");
    CHECK_THROWS_WITH(MoSphericalJoint(K0, K1, a, b, a), Contains("three different variables") && Contains("'a'"));
    CHECK_THROWS_WITH(MoSphericalJoint(K0, K1, a, b, c, xAxis, xAxis, zAxis), Contains("successive axes"));
    CHECK_THROWS_WITH(MoDoubleRevoluteJoint(K1, K2, p, xAxis, q, MoVector(1, 0, 0)), Contains("parallel"));
    CHECK_NOTHROW(MoDoubleRevoluteJoint(K1, K2, p, xAxis, q, xAxis, MoVector(0, 0, -1)));
    CHECK_THROWS_WITH(MoDoubleRevoluteJoint(K1, K2, p, xAxis, q, MoVector(0, 1, 1)),
                      Contains("second axis") && Contains("unit vector"));
    CHECK_THROWS_WITH(MoDoubleRevoluteJoint(K1, K2, p, xAxis, p, yAxis), Contains("two different variables"));
    MoSphericalJoint S(K0, K1, a, b, c);
    S.named("S");
    MoMassElement m(K1, 1.0, MoVector(0, 0, -1), sj_inertia(1.0));
    MoMapChain chain; chain << S << m;
    MoVariableList ab; ab << a << b;
    CHECK_THROWS_WITH(MoMechanicalSystem(ab, chain, K0, zAxis),
                      Contains("spherical joint") && Contains("'S'") && Contains("variable 'c'") &&
                          Contains("does not name"));
    MoDoubleRevoluteJoint D(K9, K2, p, xAxis, q, yAxis);
    D.named("D");
    MoMapChain loose; loose << S << m << D;
    MoVariableList all; all << a << b << c << p << q;
    CHECK_THROWS_WITH(MoMechanicalSystem(all, loose, K0, zAxis),
                      Contains("element 3") && Contains("'D'") && Contains("frame 'K9'") &&
                          Contains("no element upstream"));
}

TEST_CASE("the spherical joint is singular where its first and third axes coincide", "[mechanics][joints][errors]") {
    const auto SI = spherical_chain<Interval>();
    IVector x(10);
    for (int i = 0; i < 10; ++i) x(i) = Interval(0.1 * i);
    x(1) = pi_interval() / 2.0;
    CHECK_THROWS_WITH(SI.rhs(x, Interval(0.0)), Contains("mass matrix"));
    x(1) = Interval(1.2);
    CHECK_NOTHROW(SI.rhs(x, Interval(0.0)));
}
// <<Test a MOBILE model in double as printed>>
#line 3618 "lit/mechanics.nw"
TEST_CASE("a MOBILE model in double compiles as printed", "[mechanics][joints][mobile]") {
    MoFrame KO, K1, K2;
    MoAngularVariable beta;
    MoVector l(0, 0, -1);
    MoElementaryJoint R(KO, K1, beta, xAxis);
    MoRigidLink rod(K1, K2, l);
    MoReal m(1);
    MoMassElement Tip(K2, m);
    MoMapChain PendulumSolved;
    PendulumSolved << R << rod << Tip;
    MoVariableList varsODE;
    varsODE << beta;
    MoMechanicalSystem mechSysODE(varsODE, PendulumSolved, KO, zAxis);
    for (double q : {-2.0, 0.3, 1.4}) {
        Eigen::VectorXd x(2); x << q, 0.5;
        const Big ref = -Big("9.81") * sin(Big(q));
        CHECK(std::fabs(mechSysODE.rhs(x, 0.0)(1) - ref.to_double()) <= 1e-14 * 9.81);
    }
}
