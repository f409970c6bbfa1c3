// Tangled from lit/guide.nw by notangle; do not edit: edit lit/guide.nw and run make tangle.
#line 350 "lit/guide.nw"
// examples/guide_cvode.cpp — the cart-pendulum in double with CVODES (lit/guide.nw).
#include <cstdio>
#include "verimob/sundials_models.hpp"
#include "guide_cart_pendulum.hpp"
#include "guide_reading.hpp"
using namespace verimob;
using namespace verimob::guide;

int main() {
    verimob::book::BookValues values("guide_cvode");
    
// <<Simulate the nominal cart--pendulum with CVODES>>
#line 314 "lit/guide.nw"
const CartPendulumModel model;
const auto sys = ode_system(model);
CvodeSettings settings;
settings.method = Method::BDF;
settings.rtol = settings.atol = 1e-10;
const Trajectory run = integrate(sys, nominal_state(), 0.0, Output::at(time_grid(0.0, 10.0, 1000)), settings);
run.write_csv("nominal.csv");
std::printf("CVODES, BDF, rtol = atol = 1e-10, t in [0, 10]: %ld steps, %ld rhs evaluations, %ld Jacobians\n",
            run.stats.steps, run.stats.rhs_evals, run.stats.jacobian_evals);
values.number("steps", double(run.stats.steps), "%.0f");
values.number("rhs", double(run.stats.rhs_evals), "%.0f");
#line 361 "lit/guide.nw"
    
// <<Follow the energy along the nominal run>>
#line 334 "lit/guide.nw"
auto energy = [](const Eigen::VectorXd& x) {
    const double mc = 2.0, mp = 0.5, L = 0.5, k = 20.0, g = 9.81;
    const double s = x(0), th = x(1), sd = x(2), thd = x(3);
    return 0.5 * (mc + mp) * sd * sd + mp * L * std::cos(th) * sd * thd + 0.5 * mp * L * L * thd * thd -
           mp * g * L * std::cos(th) + 0.5 * k * s * s;
};
double rise = 0.0;
for (std::size_t i = 1; i < run.x.size(); ++i) rise = std::max(rise, energy(run.x[i]) - energy(run.x[i - 1]));
std::printf("energy %.6f J at t = 0, %.6f J at t = 10; largest rise %.2e J\n", energy(run.x.front()),
            energy(run.x.back()), rise);
values.number("energy-start", energy(run.x.front()), "%.4f");
values.number("energy-end", energy(run.x.back()), "%.4f");
values.number("energy-rise", rise, "%.1e");
#line 362 "lit/guide.nw"
}
