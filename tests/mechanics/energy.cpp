// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 2279 "lit/mechanics.nw"
#include <catch2/catch.hpp>
#include <cmath>
#include "verimob/models/double_pendulum.hpp"
using namespace verimob;

namespace {
double energy(const Eigen::VectorXd& x) {             // closed form, unit masses and rods, g = 9.81
    const double p1 = x(0), p2 = x(1), w1 = x(2), w2 = x(3), g = 9.81;
    const double kinetic = 0.5 * ((3.0 + 2.0 * std::cos(p2)) * w1 * w1 + 2.0 * (1.0 + std::cos(p2)) * w1 * w2 + w2 * w2);
    return kinetic - 2.0 * g * std::cos(p1) - g * std::cos(p1 + p2);
}
double max_drift(double h) {
    ModelFamily<DoublePendulum, DoublePendulumParams> f;
    Eigen::VectorXd x(4); x << 3.0 * M_PI / 4.0, -11.0 * M_PI / 20.0, 0.43, 0.67;
    const double E0 = energy(x);
    double drift = 0.0, t = 0.0;
    const int steps = static_cast<int>(std::lround(10.0 / h));
    for (int i = 0; i < steps; ++i, t += h) {
        const Eigen::VectorXd k1 = f(x, t), k2 = f(Eigen::VectorXd(x + 0.5 * h * k1), t + 0.5 * h);
        const Eigen::VectorXd k3 = f(Eigen::VectorXd(x + 0.5 * h * k2), t + 0.5 * h), k4 = f(Eigen::VectorXd(x + h * k3), t + h);
        x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        drift = std::max(drift, std::fabs(energy(x) - E0));
    }
    return drift;
}
}  // namespace

TEST_CASE("double pendulum: RK4 conserves the energy to the integrator's accuracy over 10 s", "[mechanics][energy]") {
    const double fine = max_drift(1e-3), coarse = max_drift(2e-3);
    INFO("energy drift " << fine << " at h = 1e-3, " << coarse << " at h = 2e-3");
    CHECK(fine < 1e-8 * 29.43);
    CHECK(coarse > 8.0 * fine);
}
