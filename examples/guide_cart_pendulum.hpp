// Tangled from lit/guide.nw by notangle; do not edit: edit lit/guide.nw and run make tangle.
#line 61 "lit/guide.nw"
// examples/guide_cart_pendulum.hpp — the cart-pendulum of the user guide (lit/guide.nw).
#pragma once
#include <vector>
#include <string>
#include "verimob/mobile_names.hpp"

namespace verimob::guide {
// <<Hold the data of the cart--pendulum>>
#line 81 "lit/guide.nw"
struct CartPendulumParams {
    Interval m_cart{2.0}, m_bob{0.5}, length{0.5};
    Interval stiffness{20.0}, rest_length{1.0}, damping{"0.4"};
    Interval g{"9.81"};
};
// <<Build the cart--pendulum from the elements>>
#line 99 "lit/guide.nw"
template <class t> TMoMechanicalSystem<t> cart_pendulum_chain(const CartPendulumParams& p) {
    const auto c = [](const Interval& v) { return param_cast<t>(v); };
    TMoFrame<t> K0("K0"), KA("KA"), K1("K1"), K2("K2"), K3("K3");
    TMoLinearVariable<t> s("s");
    TMoAngularVariable<t> theta("theta");
    TMoRigidLink<t> wall(K0, KA, TMoVector<t>(c(0.0), -c(p.rest_length), c(0.0)));
    TMoElementaryJoint<t> rail(K0, K1, s, yAxis);
    TMoMassElement<t> cart(K1, c(p.m_cart));
    TMoSpringDamper<t> spring(KA, K1, c(p.stiffness), c(p.rest_length), c(p.damping));
    TMoElementaryJoint<t> hinge(K1, K2, theta, xAxis);
    TMoRigidLink<t> rod(K2, K3, TMoVector<t>(c(0.0), c(0.0), -c(p.length)));
    TMoMassElement<t> bob(K3, c(p.m_bob));
    TMoMapChain<t> chain;
    chain << wall << rail << cart << spring << hinge << rod << bob;
    TMoVariableList<t> q;
    q << s << theta;
    return TMoMechanicalSystem<t>(q, chain, K0, zAxis, c(p.g));
}
// <<Wrap the chain as a model of every arithmetic>>
#line 131 "lit/guide.nw"
template <class t> struct CartPendulum {
    explicit CartPendulum(const CartPendulumParams& p = {}) : system(cart_pendulum_chain<t>(p)) {}
    const TMoMechanicalSystem<t> system;
};
using CartPendulumModel = ModelFamily<CartPendulum, CartPendulumParams>;
// <<Enter the initial boxes of the cart--pendulum>>
#line 143 "lit/guide.nw"
inline IVector nominal_box() {
    IVector x0(4);
    x0 << Interval("0.1"), Interval("0.8"), Interval(0.0), Interval(0.0);
    return x0;
}
inline Eigen::VectorXd nominal_state() { return mid(nominal_box()); }
inline IVector narrow_box() {                 // theta(0) in 0.8 +- 0.005
    IVector x0 = nominal_box();
    x0(1) = Interval("[0.795, 0.805]");
    return x0;
}
inline IVector wide_box() {                   // theta(0) in 0.8 +- 0.05
    IVector x0 = nominal_box();
    x0(1) = Interval("[0.75, 0.85]");
    return x0;
}
inline std::vector<std::string> state_names() { return {"s", "theta", "sd", "thetad"}; }
#line 72 "lit/guide.nw"
}  // namespace verimob::guide
