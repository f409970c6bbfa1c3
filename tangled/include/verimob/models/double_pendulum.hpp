// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 1553 "lit/mechanics.nw"
// verimob/models/double_pendulum.hpp — the double pendulum of the paper's Fig. 3.
#pragma once
#include "verimob/mobile_names.hpp"

namespace verimob {
struct DoublePendulumParams {
    Interval m1{1.0}, m2{1.0}, l1{1.0}, l2{1.0}, g{"9.81"};
};
// The paper's Sec. 2.4 initial state (psi1, psi2, psi1', psi2'), entered rigorously:
// psi1 = 3 pi/4 * [0.99, 1.01], psi2 = -11 pi/20, psi1' = 0.43, psi2' = 0.67.
inline IVector paper_initial_box() {
    const Interval pi = pi_interval();
    IVector x0(4);
    x0(0) = 3.0 * pi / 4.0 * Interval("[0.99, 1.01]");
    x0(1) = -11.0 * pi / 20.0;
    x0(2) = Interval("0.43");
    x0(3) = Interval("0.67");
    return x0;
}

template <class t> struct DoublePendulum {
    explicit DoublePendulum(const DoublePendulumParams& p = {}) : system(build(p)) {}
    TMoMechanicalSystem<t> system;

    static TMoMechanicalSystem<t> build(const DoublePendulumParams& p) {
        const t L1 = param_cast<t>(p.l1), L2 = param_cast<t>(p.l2), g = param_cast<t>(p.g);
        
#line 1589 "lit/mechanics.nw"
TMoFrame<t> K0, K1, K2, K3, K4;
TMoAngularVariable<t> psi1, psi2;
// transmission elements
TMoVector<t> l1(0,0,-L1), l2(0,0,-L2);
TMoElementaryJoint<t> R1(K0,K1,psi1,xAxis);
TMoElementaryJoint<t> R2(K2,K3,psi2,xAxis);
TMoRigidLink<t> rod1(K1,K2,l1),rod2(K3,K4,l2);
t m1(param_cast<t>(p.m1)),m2(param_cast<t>(p.m2));
TMoMassElement<t> Tip1(K2,m1),Tip2(K4,m2);
// the complete system
TMoMapChain<t> Pend;
Pend << R1<<rod1<<Tip1<<R2<<rod2<<Tip2;
// dynamics
TMoVariableList<t> q; q << psi1<<psi2;
TMoMechanicalSystem<t> S(q,Pend,K0,zAxis,g);
#line 1580 "lit/mechanics.nw"
        psi1.named("psi1"); psi2.named("psi2");
        K0.named("K0"); K1.named("K1"); K2.named("K2"); K3.named("K3"); K4.named("K4");
        return S;
    }
};
}  // namespace verimob
