// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 3690 "lit/mechanics.nw"
#include <catch2/catch.hpp>
#include "verimob/mobile_names.hpp"
using namespace verimob;
using Catch::Matchers::Contains;
using D = double;

TEST_CASE("masses must be certainly positive", "[mechanics][errors]") {
    TMoFrame<D> K("K");
    CHECK_THROWS_WITH(TMoMassElement<D>(K, 0.0), Contains("mass must be certainly positive") && Contains("'K'"));
    CHECK_THROWS_AS(TMoMassElement<D>(K, -1.0), MechanicsError);
    CHECK_THROWS_AS(TMoMassElement<Interval>(TMoFrame<Interval>(), Interval(-0.1, 1.0)), MechanicsError);
    Eigen::Matrix3d I = Eigen::Matrix3d::Identity(); I(2, 2) = -1.0;
    CHECK_THROWS_WITH(TMoMassElement<D>(K, 1.0, Eigen::Vector3d::Zero(), I), Contains("positive semidefinite"));
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity(); A(0, 1) = 0.1;
    CHECK_THROWS_WITH(TMoMassElement<D>(K, 1.0, Eigen::Vector3d::Zero(), A), Contains("not symmetric"));
}

TEST_CASE("joint axes must be unit vectors", "[mechanics][errors]") {
    TMoFrame<D> K0, K1;
    TMoAngularVariable<D> psi;
    CHECK_THROWS_WITH(TMoElementaryJoint<D>(K0, K1, psi, Eigen::Vector3d(1.0, 1.0, 0.0)), Contains("unit vector"));
    CHECK_THROWS_WITH(TMoElementaryJoint<D>(K0, K1, psi, Eigen::Vector3d(0.0, 0.0, 0.0)), Contains("unit vector"));
    CHECK_NOTHROW(TMoElementaryJoint<D>(K0, K1, psi, Eigen::Vector3d(0.0, 0.6, 0.8)));
}

TEST_CASE("a frame driven by two elements is refused, naming both", "[mechanics][errors]") {
    TMoFrame<D> K0("K0"), K1("K1"), K2("K2");
    TMoAngularVariable<D> a("a"), b("b");
    TMoElementaryJoint<D> R1(K0, K1, a, xAxis), R2(K0, K1, b, yAxis);
    R2.named("R2");
    TMoMassElement<D> m(K1, 1.0);
    TMoMapChain<D> chain; chain << R1 << m << R2;
    TMoVariableList<D> q; q << a << b;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(q, chain, K0, zAxis),
                      Contains("element 3") && Contains("'R2'") && Contains("frame 'K1'") &&
                      Contains("already driven by element 1"));
    TMoRigidLink<D> back(K1, K0, TMoVector<D>(1, 0, 0));
    TMoMapChain<D> loop; loop << R1 << back;
    TMoVariableList<D> qa; qa << a;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(qa, loop, K0, zAxis), Contains("element 2") && Contains("base frame"));
}

TEST_CASE("an element whose input nothing upstream drives is refused", "[mechanics][errors]") {
    TMoFrame<D> K0("K0"), K1("K1"), K2("K2"), K3("K3");
    TMoAngularVariable<D> a("a");
    TMoElementaryJoint<D> R(K0, K1, a, xAxis);
    TMoRigidLink<D> rod(K2, K3, TMoVector<D>(0, 0, -1));
    rod.named("rod");
    TMoMassElement<D> m(K3, 1.0);
    TMoMapChain<D> chain; chain << R << rod << m;
    TMoVariableList<D> q; q << a;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(q, chain, K0, zAxis),
                      Contains("element 2") && Contains("'rod'") && Contains("frame 'K2'") && Contains("no element upstream"));
    TMoMapChain<D> wrong_order; wrong_order << m << R;      // mass before the joint that drives its frame
    TMoMassElement<D> m1(K1, 1.0);
    TMoMapChain<D> early; early << m1 << R;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(q, early, K0, zAxis), Contains("element 1") && Contains("point mass"));
    TMoAngularVariable<D> b("b");
    TMoJointForce<D> torque(b, [](const D&, const D&, const D&) { return 1.0; });
    TMoMapChain<D> with_force; with_force << R << m1 << torque;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(q, with_force, K0, zAxis), Contains("element 3") && Contains("variable 'b'"));
}

TEST_CASE("the variable list must name exactly the variables the chain drives", "[mechanics][errors]") {
    TMoFrame<D> K0, K1;
    TMoAngularVariable<D> a("a"), stray("stray");
    TMoElementaryJoint<D> R(K0, K1, a, xAxis);
    TMoMassElement<D> m(K1, 1.0, TMoVector<D>(0, 0, -1));
    TMoMapChain<D> chain; chain << R << m;
    TMoVariableList<D> q; q << a << stray;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(q, chain, K0, zAxis), Contains("variable 'stray'") && Contains("no joint"));
    TMoVariableList<D> twice; twice << a << a;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(twice, chain, K0, zAxis), Contains("twice"));
    TMoVariableList<D> none;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(none, chain, K0, zAxis), Contains("empty"));
    TMoAngularVariable<D> b("b");
    TMoFrame<D> K2;
    TMoElementaryJoint<D> R2(K1, K2, b, yAxis);
    TMoMapChain<D> two; two << R << m << R2;
    TMoVariableList<D> only_a; only_a << a;
    CHECK_THROWS_WITH(TMoMechanicalSystem<D>(only_a, two, K0, zAxis), Contains("element 3") && Contains("does not name"));
}

TEST_CASE("a mass matrix that is not certainly positive definite is an error, not a NaN", "[mechanics][errors]") {
    TMoFrame<D> K0, K1, K2;
    TMoAngularVariable<D> a("a"), b("b");
    TMoElementaryJoint<D> R(K0, K1, a, xAxis), spin(K1, K2, b, yAxis);    // nothing moves with b
    TMoMassElement<D> m(K1, 1.0, TMoVector<D>(0, 0, -1));
    TMoMapChain<D> chain; chain << R << m << spin;
    TMoVariableList<D> q; q << a << b;
    TMoMechanicalSystem<D> S(q, chain, K0, zAxis);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
    CHECK_THROWS_WITH(S.rhs(x, 0.0), Contains("not certainly positive definite") && Contains("D2"));
    CHECK_THROWS_AS(S.rhs(Eigen::VectorXd::Zero(3), 0.0), MechanicsError);
}
