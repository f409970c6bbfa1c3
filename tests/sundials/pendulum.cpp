// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 2138 "lit/sundials.nw"
#include <catch2/catch.hpp>
#include "verimob/sundials.hpp"
#include "../support/big.hpp"
#include "../support/sundials_gbs.hpp"
#include "../support/sundials_pendulum.hpp"
#include "verimob/sundials_models.hpp"
using namespace verimob;
using namespace verimob::test;

namespace {
// <<Integrate the reference pendulum in 200 bits>>
#line 2157 "lit/sundials.nw"
const PendulumData<Big> big_data{Big(1.0), Big(1.0), Big(1.0), Big(1.0), Big(g_nominal())};
BigState<4> big_rhs(const BigState<4>& y) { return pendulum_rhs<Big>(y, big_data); }

// The reference at t = 1 and t = 2 with macro step 1 / steps_per_second.
std::array<BigState<4>, 2> reference_pendulum(int steps_per_second) {
    const Eigen::VectorXd x0 = pendulum_x0();
    BigState<4> y{Big(x0(0)), Big(x0(1)), Big(x0(2)), Big(x0(3))};
    const BigState<4> y1 = gbs_integrate<4>(big_rhs, y, 1.0, steps_per_second);
    const BigState<4> y2 = gbs_integrate<4>(big_rhs, y1, 1.0, steps_per_second);
    return {y1, y2};
}
const std::array<BigState<4>, 2>& reference() {
    static const auto ref = reference_pendulum(100);
    return ref;
}
#line 2149 "lit/sundials.nw"
}  // namespace

// <<Test the pendulum against the 200-bit reference>>
#line 2179 "lit/sundials.nw"
TEST_CASE("the 200-bit reference of the pendulum has converged", "[sundials][pendulum]") {
    const auto finer = reference_pendulum(200);
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 4; ++i) CHECK(abs(finer[k][i] - reference()[k][i]) < Big("1e-25"));
}

template <class Sys>
void check_against_reference(const Sys& sys, const char* name) {
    for (Method m : {Method::Adams, Method::BDF})
        for (double tol : {1e-9, 1e-12}) {
            CvodeSettings s;
            s.method = m; s.rtol = s.atol = tol;
            const Trajectory tr = integrate(sys, pendulum_x0(), 0.0, Output::at({1.0, 2.0}), s);
            const double bound = static_cast<double>(tr.stats.steps) * 2.0 * (tol * (1.0 + 6.0) + tol);
            for (int k = 0; k < 2; ++k)
                for (int i = 0; i < 4; ++i) {
                    INFO(name << ": method " << int(m) << " tol " << tol << " t = " << tr.t[k] << " "
                              << tr.state_names[i] << " = " << tr.x[k](i) << ", reference "
                              << reference()[k][i].str(20) << ", bound " << bound);
                    CHECK(abs(Big(tr.x[k](i)) - reference()[k][i]) < Big(bound));
                }
        }
}

TEST_CASE("CVODE's pendulum agrees with the 200-bit reference at t = 1 and 2 s",
    "[sundials][pendulum]") {
    check_against_reference(explicit_pendulum(), "explicit formula");
    check_against_reference(ode_system(ModelFamily<DoublePendulum, DoublePendulumParams>{}),
        "model family");
    check_against_reference(double_pendulum_system(), "parametrized chain");
}
// <<Test the energy drift of the pendulum over ten seconds>>
#line 2223 "lit/sundials.nw"
TEST_CASE("the pendulum's energy drifts over 10 s by no more than the tolerance allows",
    "[sundials][pendulum]") {
    const auto sys = explicit_pendulum();
    const PendulumData<double> d{1.0, 1.0, 1.0, 1.0, g_nominal()};
    for (Method m : {Method::Adams, Method::BDF}) {
        CvodeSettings s;
        s.method = m; s.rtol = s.atol = 1e-12;
        const Trajectory tr = integrate(sys, pendulum_x0(), 0.0,
            Output::at(time_grid(0.0, 10.0, 1000)), s);
        auto energy = [&](const Eigen::VectorXd& x) { return pendulum_energy<double>({x(0), x(1),
            x(2), x(3)}, d); };
        const double e0 = energy(tr.x.front());
        double drift = 0.0, scale = 0.0;
        for (const auto& x : tr.x) {
            drift = std::max(drift, std::fabs(energy(x) - e0));
            const PendulumData<double> no_g{1.0, 1.0, 1.0, 1.0, 0.0};
            scale = std::max({scale, pendulum_energy<double>({x(0), x(1), x(2), x(3)}, no_g),
                std::fabs(energy(x))});
        }
        INFO("method " << int(m) << ": energy drift " << drift << " at scale " << scale << " in " << tr.stats.steps << " steps");
        CHECK(drift <= 1000.0 * s.rtol * scale);
        CHECK(drift > 0.0);                       // a multistep method does not conserve E exactly
    }
}
// <<Test the pendulum's sensitivities against central differences>>
#line 2282 "lit/sundials.nw"
template <class Sys>
void check_central_differences(const Sys& sys, Method m) {
    const std::vector<double> times = time_grid(0.0, 2.0, 20);
    const std::vector<std::string> params = {"m1", "l1",
        "g"};          // a mass, a length, a force constant
    CvodeSettings s;
    s.method = m; s.rtol = s.atol = 1e-10;
    const Trajectory tr = integrate(sys, pendulum_x0(), 0.0, Output::at(times), s,
                                    {wrt_parameter("m1"), wrt_parameter("l1"), wrt_parameter("g"),
                                     wrt_initial_value("psi1")});
    CvodeSettings tight = s;
    tight.rtol = tight.atol = 1e-13;
    for (int j = 0; j < 4; ++j) {
        
// <<Solve the pendulum at the perturbed parameter or initial value>>
#line 2262 "lit/sundials.nw"
Trajectory up, down;
double step = 0.0;                                            // the perturbation actually applied
if (j < 3) {
    const double p0 = sys.nominal_parameters()(sys.parameter_index(params[j]));
    const double delta = 1e-4 * std::max(1.0, std::fabs(p0));
    up = integrate(sys.with_parameter(params[j], p0 + delta), pendulum_x0(), 0.0,
        Output::at(times), tight);
    down = integrate(sys.with_parameter(params[j], p0 - delta), pendulum_x0(), 0.0,
        Output::at(times), tight);
    step = (p0 + delta) - (p0 - delta);
} else {
    Eigen::VectorXd x_up = pendulum_x0(), x_down = pendulum_x0();
    x_up(0) += 1e-4; x_down(0) -= 1e-4;
    up = integrate(sys, x_up, 0.0, Output::at(times), tight);
    down = integrate(sys, x_down, 0.0, Output::at(times), tight);
    step = x_up(0) - x_down(0);
}
#line 2296 "lit/sundials.nw"
        for (std::size_t k = 0; k < times.size(); ++k)
            for (int i = 0; i < 4; ++i) {
                const double cd = (up.x[k](i) - down.x[k](i)) / step;
                INFO("method " << int(m) << " t = " << times[k] << " d" << tr.state_names[i] << "/d"
                               << tr.sensitivity_labels[j] << " = " << tr.s[k](i,
                                   j) << ", central difference " << cd);
                CHECK(std::fabs(tr.s[k](i, j) - cd) <= 1e-5 * (1.0 + std::fabs(tr.s[k](i, j))));
            }
    }
}

TEST_CASE("the pendulum's sensitivities agree with central differences",
    "[sundials][pendulum][sensitivity]") {
    check_central_differences(explicit_pendulum(), Method::Adams);
    check_central_differences(explicit_pendulum(), Method::BDF);
    check_central_differences(double_pendulum_system(), Method::Adams);
}
