// Tangled from lit/guide.nw by notangle; do not edit: edit lit/guide.nw and run make tangle.
#line 523 "lit/guide.nw"
// examples/guide_lohner.cpp — the cart-pendulum with Lohner's method (lit/guide.nw).
#include <cstdio>
#include <fstream>
#include "verimob/lohner.hpp"
#include "verimob/sundials_models.hpp"
#include "guide_cart_pendulum.hpp"
#include "guide_reading.hpp"
using namespace verimob;
using namespace verimob::guide;

int main() {
    verimob::book::BookValues values("guide_lohner");
    
// <<Integrate the point box and the narrow box with the Lohner solver>>
#line 405 "lit/guide.nw"
const CartPendulumModel model;
LohnerOptions options;
options.stop_at = {1.0, 2.0};
const LohnerIntegrator<CartPendulumModel> solver(model, options);
const IvpResult point = solver.integrate(nominal_box(), 0.0, 3.0, state_names());
const IvpResult narrow = solver.integrate(narrow_box(), 0.0, 3.0, state_names());
#line 536 "lit/guide.nw"
    keep(values, "point", point, "lohner_point.csv", "widths_point.csv");
    keep(values, "narrow", narrow, "lohner_narrow.csv", "widths_narrow.csv");
    
// <<Compare the enclosures with CVODES at the step ends>>
#line 469 "lit/guide.nw"
auto cvodes_at_ends = [&](const IvpResult& r) {
    std::vector<double> ends;
    for (const IvpStep& step : r.steps) ends.push_back(step.t1);
    CvodeSettings settings;
    settings.method = Method::BDF;
    settings.rtol = settings.atol = 1e-10;
    return integrate(ode_system(model), nominal_state(), 0.0, Output::at(ends), settings);
};
const Trajectory at_narrow = cvodes_at_ends(narrow), at_point = cvodes_at_ends(point);
std::size_t inside = 0;
for (std::size_t k = 0; k < narrow.steps.size(); ++k)
    inside += contains(narrow.steps[k].enclosure, at_narrow.x[k]);
double distance = 0.0;
for (std::size_t k = 0; k < point.steps.size(); ++k)
    distance = std::max(distance, (at_point.x[k] - mid(point.steps[k].enclosure)).lpNorm<Eigen::Infinity>());
std::printf("CVODES inside %zu of %zu narrow step-end boxes; largest distance from the point run %.2e\n",
            inside, narrow.steps.size(), distance);
values.number("inside", double(inside), "%.0f");
values.number("distance", distance, "%.1e");
#line 539 "lit/guide.nw"
    
// <<Write the widths of the angle at the chosen times>>
#line 495 "lit/guide.nw"
values.number("point-width-end", width(point.steps.back().enclosure(1)), "%.1e");
for (const double t : {1.0, 2.0}) {
    const std::string key = "narrow-width-" + std::to_string(int(t));
    if (t <= narrow.t_reached) values.number(key, width(narrow.at(t)(1)), "%.2g");
    else values.text(key, "--");
}
#line 540 "lit/guide.nw"
}
