// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 3798 "lit/mechanics.nw"
#include <catch2/catch.hpp>
#include <limits>
#include "verimob/mobile_names.hpp"
using namespace verimob;
using Catch::Matchers::Contains;
using D = double;

namespace {
const double infty = std::numeric_limits<double>::infinity(), qnan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("non-finite model data are refused when the model is built", "[mechanics][attacks]") {
    TMoFrame<D> K0("K0"), K1("K1"), K2("K2");
    TMoAngularVariable<D> a("a");
    CHECK_THROWS_WITH(TMoMassElement<D>(K1, infty), Contains("mass") && Contains("finite") && Contains("'K1'"));
    CHECK_THROWS_WITH(TMoMassElement<D>(K1, qnan), Contains("mass") && Contains("'K1'"));
    CHECK_THROWS_WITH(TMoMassElement<D>(K1, 1.0, TMoVector<D>(0, qnan, 0)), Contains("centre of mass"));
    Eigen::Matrix3d I = Eigen::Matrix3d::Identity(); I(1, 1) = infty;
    CHECK_THROWS_WITH(TMoMassElement<D>(K1, 1.0, Eigen::Vector3d::Zero(), I), Contains("inertia") && Contains("finite"));
    CHECK_THROWS_WITH(TMoRigidLink<D>(K1, K2, TMoVector<D>(0, 0, -infty)), Contains("offset") && Contains("finite"));
    CHECK_THROWS_WITH(TMoSpringDamper<D>(K0, K1, qnan, 1.0, 0.1), Contains("stiffness"));
    CHECK_THROWS_WITH(TMoSpringDamper<D>(K0, K1, 1.0, infty, 0.1), Contains("rest length"));
    TMoElementaryJoint<D> R(K0, K1, a, xAxis);
    TMoMassElement<D> m(K1, 1.0, TMoVector<D>(0, 0, -1));
    TMoMapChain<D> chain; chain << R << m;
    TMoVariableList<D> q; q << a;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(q, chain, K0, zAxis, qnan), Contains("gravity"));
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(q, chain, K0, zAxis, infty), Contains("gravity"));
    CHECK_THROWS_AS(TMoMassElement<Interval>(TMoFrame<Interval>(), Interval(1.0, infty)), MechanicsError);
}

TEST_CASE("a non-finite state is refused by the evaluation, naming the entry", "[mechanics][attacks]") {
    TMoFrame<D> K0("K0"), K1("K1");
    TMoAngularVariable<D> a("a");
    TMoElementaryJoint<D> R(K0, K1, a, xAxis);
    TMoMassElement<D> m(K1, 1.0, TMoVector<D>(0, 0, -1));
    TMoMapChain<D> chain; chain << R << m;
    TMoVariableList<D> q; q << a;
    const TMoMechanicalSystem<D> S(q, chain, K0, zAxis);
    Eigen::VectorXd x(2); x << 0.1, qnan;
    CHECK_THROWS_WITH(S.rhs(x, 0.0), Contains("state") && Contains("2"));
    x << infty, 0.0;
    CHECK_THROWS_WITH(S.rhs(x, 0.0), Contains("state") && Contains("1"));
    x << 0.1, 0.2;
    CHECK_THROWS_WITH(S.rhs(x, qnan), Contains("time"));
    CHECK(std::isfinite(S.rhs(x, 0.0)(1)));
}

TEST_CASE("inertia tensors: the message names the property that fails", "[mechanics][attacks]") {
    TMoFrame<D> K("K");
    auto body = [&](double a, double b, double c) {
        return TMoMassElement<D>(K, 1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(a, b, c).asDiagonal());
    };
    CHECK_THROWS_WITH(body(0.0, -1.0, 5.0), Contains("positive semidefinite"));
    CHECK_THROWS_WITH(body(1.0, 1.0, -5.0), Contains("positive semidefinite") && !Contains("symmetric"));
    CHECK_THROWS_WITH(body(1.0, 1.0, 5.0), Contains("triangle inequality"));
    CHECK_NOTHROW(body(1.0, 1.0, 2.0));                       // a thin disc: I3 = I1 + I2
    CHECK_NOTHROW(body(0.0, 1.0, 1.0));                       // a thin rod along x
    Eigen::Matrix3d rotated;                                  // a rotated box: not diagonal, valid
    rotated << 2.0, 0.5, 0.0, 0.5, 2.0, 0.0, 0.0, 0.0, 3.0;
    CHECK_NOTHROW(TMoMassElement<D>(K, 1.0, Eigen::Vector3d::Zero(), rotated));
    Eigen::Matrix3d skew = rotated; skew(0, 1) = 0.6;
    CHECK_THROWS_WITH(TMoMassElement<D>(K, 1.0, Eigen::Vector3d::Zero(), skew), Contains("not symmetric"));
}
