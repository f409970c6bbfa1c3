// Tangled from lit/guide.nw by notangle; do not edit: edit lit/guide.nw and run make tangle.
#line 645 "lit/guide.nw"
// examples/guide_tm.cpp — the cart-pendulum with a wide box: Taylor models against Lohner (lit/guide.nw).
#include <cstdio>
#include <fstream>
#include "verimob/lohner.hpp"
#include "verimob/tm_ivp.hpp"
#include "verimob/sundials_models.hpp"
#include "guide_cart_pendulum.hpp"
#include "guide_reading.hpp"
using namespace verimob;
using namespace verimob::guide;

namespace {
// <<Sample the spread of the angle at the end over a box>>
#line 613 "lit/guide.nw"
double sampled_spread(const verimob::IVector& box, double t_end, int samples) {
    using namespace verimob;
    const auto sys = ode_system(guide::CartPendulumModel{});
    CvodeSettings settings;
    settings.method = Method::BDF;
    settings.rtol = settings.atol = 1e-10;
    const double a = box(1).lower(), b = box(1).upper();
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int j = 0; j < samples; ++j) {
        Eigen::VectorXd x0 = mid(box);
        x0(1) = std::min(b, a + (b - a) * j / (samples - 1));
        const double theta = integrate(sys, x0, 0.0, Output::at({t_end}), settings).x.back()(1);
        lo = std::min(lo, theta);
        hi = std::max(hi, theta);
    }
    return hi - lo;
}
#line 658 "lit/guide.nw"
}  // namespace

int main() {
    verimob::book::BookValues values("guide_tm");
    
// <<Integrate the wide box with Taylor models and with the Lohner solver>>
#line 599 "lit/guide.nw"
const CartPendulumModel model;
const TaylorModelIntegrator<CartPendulumModel> tm_solver(model);
const LohnerIntegrator<CartPendulumModel> lohner_solver(model);
const IvpResult tm = tm_solver.integrate(wide_box(), 0.0, 3.0, state_names());
const IvpResult lohner = lohner_solver.integrate(wide_box(), 0.0, 3.0, state_names());
#line 663 "lit/guide.nw"
    keep(values, "tm", tm, "tm_wide.csv", "widths_tm.csv");
    keep(values, "lohner", lohner, "lohner_wide.csv", "widths_lohner.csv");
    
// <<Compare the Taylor-model enclosure with the true spread>>
#line 633 "lit/guide.nw"
const double spread = sampled_spread(wide_box(), 3.0, 41);
std::printf("spread of theta(3) over 41 samples of the wide box: %.4g rad\n", spread);
values.number("spread", spread, "%.3g");
if (tm.completed()) {
    const double w = width(tm.steps.back().enclosure(1));
    std::printf("Taylor models: width of theta(3) %.4g rad, %.2f times the sampled spread\n", w, w / spread);
    values.number("width-end", w, "%.3g");
    values.number("ratio", w / spread, "%.2f");
}
#line 666 "lit/guide.nw"
}
