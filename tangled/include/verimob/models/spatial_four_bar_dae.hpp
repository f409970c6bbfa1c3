// Tangled from lit/dae.nw by notangle; do not edit: edit lit/dae.nw and run make tangle.
#line 1013 "lit/dae.nw"
// verimob/models/spatial_four_bar_dae.hpp — the spatial four-bar of the paper's Fig. 11 as a DAE (lit/dae.nw).
#pragma once
#include "verimob/mechanical_system_dae.hpp"
#include "verimob/models/spatial_four_bar.hpp"

namespace verimob {
// <<Build the spatial four-bar of Fig. 11 as a DAE>>
#line 994 "lit/dae.nw"
template <class t> TMoMechanicalSystemDAE<t> spatial_four_bar_dae(const SpatialFourBarParams& p) {
    return with_spatial_four_bar_parts<t>(p, [&](SpatialFourBarParts<t> e) {
        TMoMapChain<t> tree;
        tree << e.R1 << e.link_1 << e.body1 << e.base << e.S1 << e.coupler_a << e.R2 << e.link_2 << e.R3R4
             << e.coupler_b << e.body_a << e.body2 << e.body_b;
        TMoVariableList<t> q;
        q << e.beta << e.th2 << e.th3 << e.th4 << e.th5 << e.th6 << e.th7;
        return TMoMechanicalSystemDAE<t>(q, tree, spatial_four_bar_chords(e), e.K0, zAxis, param_cast<t>(p.g));
    });
}
template <class t> struct SpatialFourBarDae {
    explicit SpatialFourBarDae(const SpatialFourBarParams& p = {}) : system(spatial_four_bar_dae<t>(p)) {}
    std::string name() const { return "spatial four-bar (DAE)"; }
    const TMoMechanicalSystemDAE<t> system;
};
using SpatialFourBarDaeModel = DaeFamily<SpatialFourBarDae, SpatialFourBarParams>;
#line 1020 "lit/dae.nw"
}  // namespace verimob
