// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 3651 "lit/mechanics.nw"
#include <catch2/catch.hpp>
#include <cmath>
#include "verimob/models/double_pendulum.hpp"
using namespace verimob;

namespace {
double energy(const Eigen::VectorXd& x) {             // the closed form, not the elements
    return double_pendulum_energy(x(0), x(1), x(2), x(3), 1.0, 1.0, 1.0, 1.0, 9.81);
}
double max_drift(double h) {
    ModelFamily<DoublePendulum, DoublePendulumParams> f;
    Eigen::VectorXd x = paper_nominal_state();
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
