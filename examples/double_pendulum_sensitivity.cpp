// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 1435 "lit/sundials.nw"
// The double pendulum's sensitivities to m1 and psi1(0), and [u].
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include "verimob/sundials_models.hpp"
#include "support/book_values.hpp"
using namespace verimob;

int main() {
    const auto sys = double_pendulum_system();
    const Eigen::VectorXd x0 = paper_nominal_state();     // models/double_pendulum.hpp
    CvodeSettings s;
    s.method = Method::Adams;
    s.rtol = s.atol = 1e-10;
    const Trajectory tr = integrate(sys, x0, 0.0, Output::at(time_grid(0.0, 2.0, 400)), s,
                                    {wrt_parameter("m1"), wrt_initial_value("psi1")});
    tr.write_csv("sensitivity.csv");
    
// <<Write the reference uncertainty of psi1>>
#line 1462 "lit/sundials.nw"
const Interval m1("[0.99, 1.01]"),
    psi10 = Interval(3.0) * pi_interval() / 4.0 * Interval("[0.99, 1.01]");
const Interval nominal_m1(1.0), nominal_psi10(x0(0));             // a point: no uncertainty
std::ofstream u("uncertainty.csv");
u << "t,psi1,lo_m1,hi_m1,lo_psi10,hi_psi10,lo_both,hi_both,width_m1,width_psi10,width_both\n";
for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const Interval a = linearized_range(tr, k, 0, {m1, nominal_psi10});
    const Interval b = linearized_range(tr, k, 0, {nominal_m1, psi10});
    const Interval c = linearized_range(tr, k, 0, {m1, psi10});
    u << tr.t[k] << "," << tr.x[k](0) << "," << a.lower() << "," << a.upper() << "," << b.lower() << ","
      << b.upper() << "," << c.lower() << "," << c.upper() << "," << width(a) << "," << width(b) << ","
      << width(c) << "\n";
    if (k == 80 || k == 200 || k == 400)
        std::printf("t = %.1f: psi1 = %.6f, dpsi1/dm1 = %.6f, dpsi1/dpsi1_0 = %.6f, linearized width over "
                    "[m1] %.4f, over [psi1(0)] %.4f\n", tr.t[k], tr.x[k](0), tr.s[k](0, 0),
                        tr.s[k](0, 1),
                    width(a), width(b));
}
std::printf("%ld steps, %ld rhs evaluations, %ld sensitivity rhs evaluations, %ld Jacobians\n",
            tr.stats.steps, tr.stats.rhs_evals, tr.stats.sensitivity_rhs_evals,
                tr.stats.jacobian_evals);
#line 1454 "lit/sundials.nw"
    
// <<Sample the spread of psi1 over the initial box at t = 0.4 and 1>>
#line 1494 "lit/sundials.nw"
CvodeSettings tight = s;
tight.rtol = tight.atol = 1e-12;
double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
for (int j = 0; j <= 20; ++j) {
    Eigen::VectorXd xj = x0;
    xj(0) = 3.0 * M_PI / 4.0 * (0.99 + 0.001 * j);
    const Trajectory tj = integrate(sys, xj, 0.0, Output::at({0.4, 1.0}), tight);
    for (int i = 0; i < 2; ++i) {
        lo[i] = std::min(lo[i], tj.x[static_cast<std::size_t>(i)](0));
        hi[i] = std::max(hi[i], tj.x[static_cast<std::size_t>(i)](0));
    }
}
std::ofstream spread("spread.csv");
spread << "t,spread\n0.4," << hi[0] - lo[0] << "\n1.0," << hi[1] - lo[1] << "\n";
verimob::book::BookValues v("double_pendulum_sensitivity");
v.number("spread-0.4", hi[0] - lo[0], "%.3g");
v.number("spread-1", hi[1] - lo[1], "%.3g");
v.number("linearized-0.4", width(linearized_range(tr, 80, 0, {nominal_m1, psi10})), "%.3g");
v.number("linearized-1", width(linearized_range(tr, 200, 0, {nominal_m1, psi10})), "%.3g");
std::printf("sampled spread of psi1 over [psi1(0)]: %.4g at t = 0.4, %.4g at t = 1\n", hi[0] - lo[0],
            hi[1] - lo[1]);
#line 1455 "lit/sundials.nw"
}
