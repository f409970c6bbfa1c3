// Tangled from lit/dae.nw by notangle; do not edit: edit lit/dae.nw and run make tangle.
#line 976 "lit/dae.nw"
// verimob/models/four_bar_dae.hpp — the planar four-bar of the paper's Fig. 13 as a DAE (lit/dae.nw).
#pragma once
#include "verimob/mechanical_system_dae.hpp"
#include "verimob/models/four_bar.hpp"

namespace verimob {
// <<Build the planar four-bar of Fig. 13 as a DAE>>
#line 945 "lit/dae.nw"
template <class t> TMoMechanicalSystemDAE<t> four_bar_dae(const FourBarParams& data) {
    const auto c = [](const Interval& v) { return param_cast<t>(v); };
    TMoFrame<t> K0("K0"), K1("K1"), K2("K2"), K3("K3"), K4("K4"), K5("K5");
    TMoAngularVariable<t> phi1("phi1"), phi2("phi2");
    TMoElementaryJoint<t> R1(K0, K1, phi1, xAxis), R2(K3, K4, phi2, xAxis);
    TMoRigidLink<t> rod1(K1, K2, TMoVector<t>(c(0.0), c(0.0), -c(data.rod1)));
    TMoRigidLink<t> rod2(K4, K5, TMoVector<t>(c(0.0), c(0.0), -c(data.rod2)));
    TMoRigidLink<t> offsetToSecondPendulum(K0, K3, TMoVector<t>(c(0.0), c(data.pivots), c(0.0)));
    TMoMapChain<t> dependentChain;
    dependentChain << R2 << rod2;
    TMoLinearVariable<t> chordOffset("gap");
    TMoChordPointPointQuadratic<t> chord(K2, K5, chordOffset, dependentChain);
    chord.closes_at(c(data.coupler));
    TMoMassElement<t> Tip1(K2, c(data.m1)), Tip2(K5, c(data.m2));
    TMoMapChain<t> Pendulum;
    Pendulum << R1 << rod1 << Tip1 << offsetToSecondPendulum << R2 << rod2 << Tip2;
    TMoVariableList<t> varsDAE;
    varsDAE << phi1 << phi2;
    TMoChordList<t> constraintEquations;
    constraintEquations << chord;
    return TMoMechanicalSystemDAE<t>(varsDAE, Pendulum, constraintEquations, K0, zAxis, c(data.g));
}
template <class t> struct FourBarDae {
    explicit FourBarDae(const FourBarParams& p = {}) : system(four_bar_dae<t>(p)) {}
    std::string name() const { return "planar four-bar (DAE)"; }
    const TMoMechanicalSystemDAE<t> system;
};
using FourBarDaeModel = DaeFamily<FourBarDae, FourBarParams>;
#line 983 "lit/dae.nw"
}  // namespace verimob
