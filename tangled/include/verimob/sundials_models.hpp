// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 101 "lit/sundials.nw"
// verimob/sundials_models.hpp — the mechanical models of the book as ODE systems for CVODES.
#pragma once
#include "verimob/mobile_names.hpp"
#include "verimob/models/double_pendulum.hpp"
#include "verimob/sundials.hpp"

namespace verimob {
// <<Make an ODE system from a model family>>
#line 1259 "lit/sundials.nw"
template <template <class> class Model, class Params>
auto ode_system(const ModelFamily<Model, Params>& family) {
    return ode_system(family, family.state_names());
}
// <<Define a mechanical model with differentiable parameters>>
#line 1279 "lit/sundials.nw"
template <class Build>
struct MechanicalModel {
    Build build;       // build(const VectorX<U>& p) -> MechanicalSystem<U>
    template <class U> VectorX<U> operator()(const VectorX<U>& x, const U& t,
        const VectorX<U>& p) const {
        auto system = build(p);
        return system.rhs(x, t);
    }
};

template <class Build>
auto mechanical_system(Build build, std::vector<std::string> state_names,
                       std::vector<NamedValue> parameters) {
    return OdeSystem<MechanicalModel<Build>>(MechanicalModel<Build>{std::move(build)},
                                             std::move(state_names), std::move(parameters));
}
// <<Build the double pendulum of Fig. 3 from a parameter vector>>
#line 1303 "lit/sundials.nw"
template <class t>
TMoMechanicalSystem<t> double_pendulum_chain(const VectorX<t>& p) {     // p = (m1, m2, l1, l2, g)
    return double_pendulum_chain(p(0), p(1), p(2), p(3), p(4));
}

// The same as an ODE system with the nominal data of DoublePendulumParams.
inline auto double_pendulum_system(const DoublePendulumParams& d = {}) {
    return mechanical_system([](const auto& p) { return double_pendulum_chain(p); },
                             {"psi1", "psi2", "psi1d", "psi2d"},
                             {{"m1", mid(d.m1)}, {"m2", mid(d.m2)}, {"l1", mid(d.l1)},
                                 {"l2", mid(d.l2)},
                              {"g", mid(d.g)}});
}
#line 111 "lit/sundials.nw"
}  // namespace verimob
