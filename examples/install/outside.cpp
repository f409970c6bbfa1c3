// Tangled from lit/guide.nw by notangle; do not edit: edit lit/guide.nw and run make tangle.
#line 916 "lit/guide.nw"
// examples/install/outside.cpp — a program of one's own against an installed Verimob (lit/guide.nw).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <verimob/lohner.hpp>
using namespace verimob;

namespace {
// <<Write the damped oscillator as a generic callable>>
#line 828 "lit/guide.nw"
const auto damped_oscillator = [](const auto& x, const auto& /*t*/) {
    auto dx = x;                          // a vector of whatever arithmetic the solver asks for
    dx(0) = x(1);
    dx(1) = -x(0) - 0.5 * x(1);
    return dx;
};
// <<Enclose the damped oscillator's closed-form solution>>
#line 850 "lit/guide.nw"
IVector oscillator_closed_form(double x0, double v0, double t) {
    const Interval a(x0), b(v0), tt(t), delta = Interval(1.0) / 4.0, omega = sqrt(Interval(15.0)) / 4.0;
    const Interval e = exp(-delta * tt), c = cos(omega * tt), s = sin(omega * tt);
    IVector x(2);
    x << e * (a * c + (b + delta * a) / omega * s), e * (b * c - (a + delta * b) / omega * s);
    return x;
}
#line 926 "lit/guide.nw"
}  // namespace

int main() {
    
// <<Integrate the damped oscillator over ten seconds from a box>>
#line 864 "lit/guide.nw"
IVector box(2);
box << Interval("[0.9, 1.1]"), Interval("[-0.1, 0.1]");
const LohnerIntegrator solver(damped_oscillator);
const IvpResult r = solver.integrate(box, 0.0, 10.0, {"x", "v"});
if (!r.completed()) {
    std::fprintf(stderr, "outside: FAILED: stopped at t = %g: %s (%s)\n", r.t_reached, to_string(r.status),
                 r.message.c_str());
    return EXIT_FAILURE;
}
#line 930 "lit/guide.nw"
    
// <<Check every step-end enclosure against the closed form>>
#line 887 "lit/guide.nw"
const double corners[4][2] = {{box(0).lower(), box(1).lower()}, {box(0).lower(), box(1).upper()},
                              {box(0).upper(), box(1).lower()}, {box(0).upper(), box(1).upper()}};
double excess = 0.0;
for (const IvpStep& step : r.steps) {
    IVector range = oscillator_closed_form(corners[0][0], corners[0][1], step.t1);
    for (const auto& corner : corners) {
        const IVector exact = oscillator_closed_form(corner[0], corner[1], step.t1);
        for (Eigen::Index i = 0; i < 2; ++i)
            if (!intersect(step.enclosure(i), exact(i))) {
                std::fprintf(stderr, "outside: FAILED: at t = %.17g the enclosure of %s misses the closed form\n",
                             step.t1, i == 0 ? "x" : "v");
                return EXIT_FAILURE;
            }
        range = hull(range, exact);
    }
    for (Eigen::Index i = 0; i < 2; ++i) excess = std::max(excess, width(step.enclosure(i)) - width(range(i)));
}
const IVector end = r.steps.back().enclosure;
std::printf("outside: verified on [0, 10] in %zu steps; x(10) in [%.12f, %.12f], v(10) in [%.12f, %.12f]\n",
            r.steps.size(), end(0).lower(), end(0).upper(), end(1).lower(), end(1).upper());
std::printf("outside: every step end meets the closed form at the four corners; wider than the range by %.1e\n",
            excess);
if (!(excess <= 1e-8)) {
    std::fprintf(stderr, "outside: FAILED: an enclosure is wider than the range by %.3g\n", excess);
    return EXIT_FAILURE;
}
#line 931 "lit/guide.nw"
    return EXIT_SUCCESS;
}
