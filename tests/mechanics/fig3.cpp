// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 2934 "lit/mechanics.nw"
#include <catch2/catch.hpp>
#include "verimob/models/double_pendulum.hpp"
using namespace verimob;

template <class t> TMoMechanicalSystem<t> figure3() {
TMoFrame<t> K0, K1, K2, K3, K4;
TMoAngularVariable<t> psi1, psi2;
// transmission elements
TMoVector<t> l1(0,0,-1), l2(0,0,-1);
TMoElementaryJoint<t> R1(K0,K1,psi1,xAxis);
TMoElementaryJoint<t> R2(K2,K3,psi2,xAxis);
TMoRigidLink<t> rod1(K1,K2,l1),rod2(K3,K4,l2);
t m1(1),m2(1);
TMoMassElement<t> Tip1(K2,m1),Tip2(K4,m2);
// the complete system
TMoMapChain<t> Pend;
Pend << R1<<rod1<<Tip1<<R2<<rod2<<Tip2;
// dynamics
TMoVariableList<t> q; q << psi1<<psi2;
TMoMechanicalSystem<t> S(q,Pend,K0,zAxis);
return S;
}

TEST_CASE("the model of the paper's Fig. 3 compiles as printed and equals the model header", "[mechanics][fig3]") {
    auto S = figure3<double>();
    DoublePendulum<double> model;
    Eigen::VectorXd x(4); x << 2.356194490192345, -1.727875959474386, 0.43, 0.67;
    CHECK(S.rhs(x, 0.0) == model.system.rhs(x, 0.0));
    auto SI = figure3<Interval>();
    const IVector xi = x.cast<Interval>();
    const IVector fi = SI.rhs(xi, Interval(0.0));
    CHECK(contains(fi, S.rhs(x, 0.0)));
    CHECK(S.variables()[0].name() == "q1");                 // unnamed variables are named by position
}
