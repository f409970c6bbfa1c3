// Tangled from lit/closedloop.nw by notangle; do not edit: edit lit/closedloop.nw and run make tangle.
#line 2622 "lit/closedloop.nw"
#include "../support/prelude.hpp"
#include "verimob/lohner.hpp"
#include "verimob/models/four_bar.hpp"

// <<Enclose the energy of the four-bar over a box of states>>
#line 2631 "lit/closedloop.nw"
Interval four_bar_energy(const IVector& x) {
    const FourBar<Interval> model;
    IVector q(1), qd(1), qdd(1);
    q << x(0); qd << x(1); qdd << Interval(0.0);
    const Workspace<Interval> ws = model.system.kinematics(q, qd, qdd);
    Interval E(0.0);
    for (const char* name : {"K2", "K5"}) {
        const FrameState<Interval>& K = ws[model.system.frame_named(name)];
        const Vector3<Interval> v = mul(K.R, K.v);                   // m = 1 for both tips
        E += 0.5 * dot(v, v) + Interval("9.81") * K.r(2);
    }
    return E;
}
// <<Test that the Lohner enclosures of the four-bar keep the energy>>
#line 2647 "lit/closedloop.nw"
TEST_CASE("the Lohner enclosures of the four-bar contain the initial energy", "[closedloop][lohner]") {
    const FourBarModel model;
    const IVector x0 = four_bar_initial_box();
    const Interval E0 = four_bar_energy(x0);
    const IvpResult run = LohnerIntegrator<FourBarModel>(model, LohnerOptions{}).integrate(x0, 0.0, 1.0);
    REQUIRE(run.completed());
    REQUIRE(run.steps.size() > 10);
    for (const IvpStep& s : run.steps) {
        const Interval E = four_bar_energy(s.enclosure);
        INFO("t = " << s.t1 << ", E = " << E << ", E0 = " << E0);
        CHECK(E.lower() <= E0.upper());
        CHECK(E0.lower() <= E.upper());
        CHECK(width(E) < 1e-9);
    }
}
