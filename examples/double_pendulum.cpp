// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 1618 "lit/mechanics.nw"
// examples/double_pendulum.cpp — the paper's Fig. 3 model in double and in intervals.
#include <cstdio>
#include <fstream>
#include <iostream>
#include "verimob/models/double_pendulum.hpp"
using namespace verimob;

int main() {
    const ModelFamily<DoublePendulum, DoublePendulumParams> family;
    
#line 1634 "lit/mechanics.nw"
const Interval pi = pi_interval();
const Interval psi1 = 3.0 * pi / 4.0, psi2 = -11.0 * pi / 20.0;
IVector x0(4);
x0 << hull(psi1 * Interval("0.99"), psi1 * Interval("1.01")), psi2, Interval("0.43"), Interval("0.67");
Eigen::VectorXd x = mid(x0);
#line 1628 "lit/mechanics.nw"
    
#line 1642 "lit/mechanics.nw"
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
#line 1629 "lit/mechanics.nw"
    
#line 1664 "lit/mechanics.nw"
const auto energy = [&](const Eigen::VectorXd& s) {
    const Eigen::MatrixXd M = family.mass_matrix(Eigen::VectorXd(s.head(2)));
    const double kinetic = 0.5 * s.tail(2).dot(M * s.tail(2));
    return kinetic - 9.81 * (2.0 * std::cos(s(0)) + std::cos(s(0) + s(1)));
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
#line 1630 "lit/mechanics.nw"
}
