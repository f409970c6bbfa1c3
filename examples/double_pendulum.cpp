// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 2273 "lit/mechanics.nw"
// examples/double_pendulum.cpp — the paper's Fig. 3 model in double and in intervals.
#include <cstdio>
#include <fstream>
#include <iostream>
#include "verimob/models/double_pendulum.hpp"
using namespace verimob;

int main() {
    const ModelFamily<DoublePendulum, DoublePendulumParams> family;
    
// <<Enter the paper's initial state>>
#line 2289 "lit/mechanics.nw"
const IVector x0 = paper_initial_box();
Eigen::VectorXd x = paper_nominal_state();
#line 2283 "lit/mechanics.nw"
    
// <<Evaluate the right-hand side in double and in intervals>>
#line 2294 "lit/mechanics.nw"
const Eigen::VectorXd f = family(x, 0.0);
const IVector fi = family(x0, Interval(0.0));
const IVector fm = mean_value_enclosure(family, x0, Interval(0.0));
std::ofstream rhs("rhs.csv");
rhs.precision(17);
rhs << "component,double,lower,upper,width,mean_value_lower,mean_value_upper,mean_value_width\n";
const auto names = family.state_names();
std::printf("f(x0) for the paper's initial state (psi1 +- 1%%): double, interval, mean-value form\n");
for (int i = 0; i < 4; ++i) {
    rhs << names[i] << "'," << f(i) << ',' << fi(i).lower() << ',' << fi(i).upper() << ',' << width(fi(i)) << ','
        << fm(i).lower() << ',' << fm(i).upper() << ',' << width(fm(i)) << '\n';
    std::printf("  %-7s %+.12f  [%+.6f, %+.6f] (width %.3e)  [%+.6f, %+.6f] (width %.3e)\n",
                (names[i] + "'").c_str(), f(i), fi(i).lower(), fi(i).upper(), width(fi(i)), fm(i).lower(),
                fm(i).upper(), width(fm(i)));
    if (!contains(fi(i), f(i)) || !contains(fm(i), f(i))) {
        std::printf("error: an enclosure misses the double value\n");
        return 1;
    }
}
#line 2284 "lit/mechanics.nw"
    
// <<Simulate the nominal pendulum and write its trajectory>>
#line 2316 "lit/mechanics.nw"
const DoublePendulumParams& p = family.params();
const auto energy = [&](const Eigen::VectorXd& s) {
    return double_pendulum_energy(s(0), s(1), s(2), s(3), mid(p.m1), mid(p.m2), mid(p.l1), mid(p.l2), mid(p.g));
};
std::ofstream traj("trajectory.csv");
traj.precision(12);
traj << "t,psi1,psi2,psi1d,psi2d,energy\n";
const double h = 1e-3;
const double E0 = energy(x);
double drift = 0.0;
for (int i = 0; i <= 2000; ++i) {
    const double t = i * h;
    if (i % 10 == 0) traj << t << ',' << x(0) << ',' << x(1) << ',' << x(2) << ',' << x(3) << ',' << energy(x) << '\n';
    drift = std::max(drift, std::fabs(energy(x) - E0));
    const Eigen::VectorXd k1 = family(x, t), k2 = family(Eigen::VectorXd(x + 0.5 * h * k1), t + 0.5 * h);
    const Eigen::VectorXd k3 = family(Eigen::VectorXd(x + 0.5 * h * k2), t + 0.5 * h);
    const Eigen::VectorXd k4 = family(Eigen::VectorXd(x + h * k3), t + h);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}
std::printf("RK4, h = 1e-3, 2 s: psi1(2) = %.10f, max energy drift %.2e (E0 = %.6f)\n", x(0), drift, E0);
std::printf("wrote rhs.csv and trajectory.csv\n");
#line 2285 "lit/mechanics.nw"
}
