// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 165 "lit/mechanics.nw"
// verimob/models/double_pendulum.hpp — the double pendulum of the paper: closed form and Fig. 3 chain.
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>
#include "verimob/mobile_names.hpp"

namespace verimob {
// <<Hold the data and the initial box of the paper's double pendulum>>
#line 2152 "lit/mechanics.nw"
struct DoublePendulumParams {
    Interval m1{1.0}, m2{1.0}, l1{1.0}, l2{1.0}, g{"9.81"};
};
inline IVector paper_initial_box() {
    const Interval pi = pi_interval();
    IVector x0(4);
    x0(0) = 3.0 * pi / 4.0 * Interval("[0.99, 1.01]");
    x0(1) = -11.0 * pi / 20.0;
    x0(2) = Interval("0.43");
    x0(3) = Interval("0.67");
    return x0;
}
inline Eigen::VectorXd paper_nominal_state() {      // 3 pi/4, -11 pi/20, 0.43, 0.67 as doubles
    IVector x0 = paper_initial_box();
    x0(0) = 3.0 * pi_interval() / 4.0;
    return mid(x0);
}
inline std::vector<std::string> double_pendulum_state_names() { return {"psi1", "psi2", "psi1d", "psi2d"}; }
// <<Write the mass matrix and the forces of the double pendulum>>
#line 2098 "lit/mechanics.nw"
template <class S> struct DoublePendulumEquations {
    S M11, M12, M22, Q1, Q2;
    S sin_psi2;                          // for the factored determinant
};
template <class S>
DoublePendulumEquations<S> double_pendulum_equations(const S& psi1, const S& psi2, const S& w1, const S& w2,
                                                     const S& m1, const S& m2, const S& l1, const S& l2,
                                                     const S& g) {
    using std::sin; using std::cos;
    const S s1 = sin(psi1), s2 = sin(psi2), c2 = cos(psi2), s12 = sin(psi1 + psi2);
    const S a = m2 * l1 * l2, m2l22 = m2 * sqr(l2);
    DoublePendulumEquations<S> e{(m1 + m2) * sqr(l1) + m2l22 + S(2.0) * a * c2, m2l22 + a * c2, m2l22,
                                 a * s2 * (S(2.0) * w1 * w2 + sqr(w2)) - (m1 + m2) * g * l1 * s1 - m2 * g * l2 * s12,
                                 -(a * s2 * sqr(w1)) - m2 * g * l2 * s12, s2};
    return e;
}
// <<Solve the closed form by Cramer's rule and write the energy>>
#line 2126 "lit/mechanics.nw"
enum class DeterminantForm { Expanded, Factored };

template <class S>
std::array<S, 2> double_pendulum_accelerations(const DoublePendulumEquations<S>& e, const S& m1, const S& m2,
                                               const S& l1, const S& l2, DeterminantForm form) {
    const S det = form == DeterminantForm::Expanded ? S(e.M11 * e.M22 - sqr(e.M12))
                                                    : S(m2 * sqr(l1 * l2) * (m1 + m2 * sqr(e.sin_psi2)));
    return {S((e.M22 * e.Q1 - e.M12 * e.Q2) / det), S((e.M11 * e.Q2 - e.M12 * e.Q1) / det)};
}
template <class S>
S double_pendulum_energy(const S& psi1, const S& psi2, const S& w1, const S& w2, const S& m1, const S& m2,
                         const S& l1, const S& l2, const S& g) {
    using std::cos;
    const auto e = double_pendulum_equations(psi1, psi2, w1, w2, m1, m2, l1, l2, g);
    const S kinetic = S(0.5) * (e.M11 * sqr(w1) + S(2.0) * e.M12 * w1 * w2 + e.M22 * sqr(w2));
    return kinetic - (m1 + m2) * g * l1 * cos(psi1) - m2 * g * l2 * cos(psi1 + psi2);
}
// <<Evaluate the closed form as a right-hand side>>
#line 2178 "lit/mechanics.nw"
struct DoublePendulumFormula {
    DoublePendulumParams params{};
    DeterminantForm form = DeterminantForm::Factored;
    std::vector<std::string> state_names() const { return double_pendulum_state_names(); }
    template <class U> VectorX<U> operator()(const VectorX<U>& x, const U& /*t*/) const {
        const U m1 = param_cast<U>(params.m1), m2 = param_cast<U>(params.m2);
        const U l1 = param_cast<U>(params.l1), l2 = param_cast<U>(params.l2), g = param_cast<U>(params.g);
        const auto e = double_pendulum_equations(x(0), x(1), x(2), x(3), m1, m2, l1, l2, g);
        const auto qdd = double_pendulum_accelerations(e, m1, m2, l1, l2, form);
        VectorX<U> dx(4);
        dx(0) = x(2);
        dx(1) = x(3);
        dx(2) = qdd[0];
        dx(3) = qdd[1];
        return dx;
    }
};
// <<Build the double pendulum of Fig. 3>>
#line 2209 "lit/mechanics.nw"
template <class t>
TMoMechanicalSystem<t> double_pendulum_chain(const t& mass1, const t& mass2, const t& L1, const t& L2,
                                             const t& g) {
    
// <<Write the chain of Fig. 3 with the data as arguments>>
#line 2244 "lit/mechanics.nw"
TMoFrame<t> K0, K1, K2, K3, K4;
TMoAngularVariable<t> psi1, psi2;
// transmission elements
TMoVector<t> l1(t(0.0), t(0.0), -L1), l2(t(0.0), t(0.0), -L2);
TMoElementaryJoint<t> R1(K0,K1,psi1,xAxis);
TMoElementaryJoint<t> R2(K2,K3,psi2,xAxis);
TMoRigidLink<t> rod1(K1,K2,l1),rod2(K3,K4,l2);
t m1(mass1),m2(mass2);
TMoMassElement<t> Tip1(K2,m1),Tip2(K4,m2);
// the complete system
TMoMapChain<t> Pend;
Pend << R1<<rod1<<Tip1<<R2<<rod2<<Tip2;
// dynamics
TMoVariableList<t> q; q << psi1<<psi2;
TMoMechanicalSystem<t> S(q,Pend,K0,zAxis,g);
#line 2213 "lit/mechanics.nw"
    psi1.named("psi1"); psi2.named("psi2");
    K0.named("K0"); K1.named("K1"); K2.named("K2"); K3.named("K3"); K4.named("K4");
    return S;
}
template <class t> struct DoublePendulum {
    explicit DoublePendulum(const DoublePendulumParams& p = {})
        : system(double_pendulum_chain(param_cast<t>(p.m1), param_cast<t>(p.m2), param_cast<t>(p.l1),
                                       param_cast<t>(p.l2), param_cast<t>(p.g))) {}
    const TMoMechanicalSystem<t> system;
};
// <<Evaluate the chain with its data as parameters>>
#line 2232 "lit/mechanics.nw"
struct DoublePendulumChainWithData {
    DoublePendulumParams params{};       // the nominal data, named by parameters()
    template <class U> VectorX<U> operator()(const VectorX<U>& x, const U& t, const VectorX<U>& p) const {
        return double_pendulum_chain(p(0), p(1), p(2), p(3), p(4)).rhs(x, t);
    }
    std::vector<std::pair<std::string, Interval>> parameters() const {
        return {{"m1", params.m1}, {"m2", params.m2}, {"l1", params.l1}, {"l2", params.l2}, {"g", params.g}};
    }
};
#line 180 "lit/mechanics.nw"
}  // namespace verimob
