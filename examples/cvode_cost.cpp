// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 1599 "lit/sundials.nw"
// The double pendulum with CVODE: Adams/BDF, AD/DQ Jacobians, fixed point; the counts (lit/sundials.nw).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include "verimob/models/double_pendulum.hpp"
#include "verimob/sundials_models.hpp"
#include "support/book_values.hpp"
using namespace verimob;

int main(int argc, char** argv) {
    const bool full = argc > 1 && std::string(argv[1]) == "--full";      // make bench: time as well
    const ModelFamily<DoublePendulum, DoublePendulumParams> family;
    const DoublePendulumFormula formula;
    const auto sys = ode_system(family);
    const auto sys_formula = ode_system(formula, formula.state_names());
    const Eigen::VectorXd x0 = paper_nominal_state();     // models/double_pendulum.hpp
    std::ofstream rows("counts.tex");
    double fewest = HUGE_VAL, most = 0.0, adams_steps = 0.0, bdf_steps = 0.0;
    for (Method m : {Method::Adams, Method::BDF})
        for (double tol : {1e-8, 1e-12})
            for (int variant = 0; variant < (m == Method::Adams ? 3 : 2); ++variant) {
                
// <<Count the work of one configuration>>
#line 1640 "lit/sundials.nw"
CvodeSettings s;
s.method = m;
s.rtol = s.atol = tol;
s.jacobian = variant == 1 ? JacobianSource::DifferenceQuotient : JacobianSource::AD;
s.iteration = variant == 2 ? Iteration::FixedPoint : Iteration::Newton;
const Trajectory tr = integrate(sys, x0, 0.0, Output::at({10.0}), s);
const auto& st = tr.stats;
const char* jac = variant == 0 ? "AD" : variant == 1 ? "DQ" : "fixed point";
char line[256];
std::snprintf(line, sizeof line, "%s & $10^{%d}$ & %s & %ld & %ld & %ld & %ld & %ld \\\\\n",
              m == Method::Adams ? "Adams" : "BDF", static_cast<int>(std::lround(std::log10(tol))), jac, st.steps,
              st.rhs_evals, st.rhs_evals_for_jacobian, st.jacobian_evals, st.nonlinear_convergence_failures);
std::fputs(line, stdout);
rows << line;
if (variant < 2 && st.jacobian_evals > 0) {
    const double per = static_cast<double>(st.steps) / static_cast<double>(st.jacobian_evals);
    fewest = std::min(fewest, per);
    most = std::max(most, per);
}
if (tol == 1e-12 && variant == 0) (m == Method::Adams ? adams_steps : bdf_steps) = static_cast<double>(st.steps);
#line 1624 "lit/sundials.nw"
                if (full) {
                    
// <<Time the configuration on both forms of the model>>
#line 1666 "lit/sundials.nw"
const auto best_ms = [&](const auto& system) {
    double best = HUGE_VAL;
    for (int rep = 0; rep < 5; ++rep) {
        const auto start = std::chrono::steady_clock::now();
        (void)integrate(system, x0, 0.0, Output::at({10.0}), s);
        const auto stop = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::milli>(stop - start).count());
    }
    return best;
};
std::printf("    best of five: elements %.2f ms, formula %.2f ms\n", best_ms(sys), best_ms(sys_formula));
#line 1626 "lit/sundials.nw"
                }
            }
    verimob::book::BookValues v("cvode_cost");
    v.number("fewest-steps-per-jacobian", fewest, "%.0f");
    v.number("most-steps-per-jacobian", most, "%.0f");
    v.number("adams-over-bdf", adams_steps / bdf_steps, "%.2g");
}
