// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 1333 "lit/sundials.nw"
// The double pendulum of Fig. 3 over [0, 10] s, Adams, rtol = atol = 1e-12.
#include <cmath>
#include <cstdio>
#include <fstream>
#include "verimob/sundials_models.hpp"
#include "support/book_values.hpp"
using namespace verimob;

int main() {
    const ModelFamily<DoublePendulum, DoublePendulumParams> pendulum;
    const auto sys = ode_system(pendulum);
    const Eigen::VectorXd x0 = paper_nominal_state();     // models/double_pendulum.hpp
    CvodeSettings s;
    s.method = Method::Adams;
    s.rtol = s.atol = 1e-12;
    const Trajectory tr = integrate(sys, x0, 0.0, Output::at(time_grid(0.0, 10.0, 1000)), s);
    tr.write_csv("pendulum.csv");
    
// <<Write the step sizes of the pendulum run>>
#line 1356 "lit/sundials.nw"
const Trajectory steps = integrate(sys, x0, 0.0, Output::every_step(10.0), s);
std::ofstream h("steps.csv");
h << "t,h\n";
for (std::size_t k = 1; k < steps.t.size(); ++k)
    h << steps.t[k] << "," << steps.t[k] - steps.t[k - 1] << "\n";
#line 1351 "lit/sundials.nw"
    
// <<Print the statistics and the energy drift of the pendulum run>>
#line 1364 "lit/sundials.nw"
const double g = mid(pendulum.params().g);
auto energy = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd q = x.head(2), qd = x.tail(2);
    const double kinetic = 0.5 * qd.dot(pendulum.mass_matrix(q) * qd);
    return kinetic - 2.0 * g * std::cos(q(0)) - g * std::cos(q(0) + q(1));   // m1 = m2 = l1 = l2 = 1
};
double drift = 0.0;
for (const auto& x : tr.x) drift = std::max(drift, std::fabs(energy(x) - energy(tr.x.front())));
const auto& st = tr.stats;
std::printf("Adams, rtol = atol = 1e-12, t in [0, 10]: %ld steps, %ld rhs evaluations, %ld Jacobians (AD), "
            "%ld error test failures, last order %d\n",
            st.steps, st.rhs_evals, st.jacobian_evals, st.error_test_failures, st.last_order);
std::printf("psi1(10) = %.12f, psi2(10) = %.12f; energy %.12f, largest drift %.3g\n",
    tr.x.back()(0),
            tr.x.back()(1), energy(tr.x.front()), drift);
verimob::book::BookValues v("double_pendulum_cvode");
v.number("steps", static_cast<double>(st.steps), "%.0f");
v.number("rhs", static_cast<double>(st.rhs_evals), "%.0f");
v.number("energy", energy(tr.x.front()), "%.3g");
const int drift_exponent = drift > 0.0 ? static_cast<int>(std::floor(std::log10(drift))) : 0;
v.number("drift-mantissa", drift / std::pow(10.0, drift_exponent), "%.1f");
v.number("drift-exponent", drift_exponent, "%.0f");
#line 1352 "lit/sundials.nw"
}
