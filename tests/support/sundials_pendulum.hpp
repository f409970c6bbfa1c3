// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 1733 "lit/sundials.nw"
// tests/support/sundials_pendulum.hpp — the closed-form double pendulum with a parameter vector.
#pragma once
#include <array>
#include "verimob/models/double_pendulum.hpp"
#include "verimob/sundials.hpp"

namespace verimob::test {
template <class T> struct PendulumData { T m1, m2, l1, l2, g; };

template <class T>
std::array<T, 4> pendulum_rhs(const std::array<T, 4>& x, const PendulumData<T>& d) {
    const auto e = double_pendulum_equations(x[0], x[1], x[2], x[3], d.m1, d.m2, d.l1, d.l2, d.g);
    const auto qdd = double_pendulum_accelerations(e, d.m1, d.m2, d.l1, d.l2, DeterminantForm::Expanded);
    return {x[2], x[3], qdd[0], qdd[1]};
}
template <class T> T pendulum_energy(const std::array<T, 4>& x, const PendulumData<T>& d) {
    return double_pendulum_energy(x[0], x[1], x[2], x[3], d.m1, d.m2, d.l1, d.l2, d.g);
}

// The same as an ODE system for the integrator, with parameters m1, m2, l1, l2, g.
struct ExplicitPendulum {
    template <class U> VectorX<U> operator()(const VectorX<U>& x, const U&,
        const VectorX<U>& p) const {
        const auto f = pendulum_rhs<U>({x(0), x(1), x(2), x(3)}, {p(0), p(1), p(2), p(3), p(4)});
        VectorX<U> r(4);
        r << f[0], f[1], f[2], f[3];
        return r;
    }
};
inline double g_nominal() { return mid(Interval("9.81")); }
inline auto explicit_pendulum() {
    return ode_system(ExplicitPendulum{}, double_pendulum_state_names(),
                      {{"m1", 1.0}, {"m2", 1.0}, {"l1", 1.0}, {"l2", 1.0}, {"g", g_nominal()}});
}
inline Eigen::VectorXd pendulum_x0() { return paper_nominal_state(); }
}  // namespace verimob::test
