// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 1881 "lit/sundials.nw"
#include <random>
#include "verimob/sundials.hpp"
#include "../support/prelude.hpp"

namespace {
// <<Define the linear test system>>
#line 1899 "lit/sundials.nw"
struct Linear {
    template <class U> VectorX<U> operator()(const VectorX<U>& x, const U&,
        const VectorX<U>& p) const {
        VectorX<U> f(3);
        f << x(1), -(p(0) * p(0)) * x(0), -(p(1) * x(2));
        return f;
    }
};
auto linear_system() { return ode_system(Linear{}, {"y", "v", "w"},
    {{"omega", 2.0}, {"lambda", 0.5}}); }
const Eigen::Vector3d linear_x0(1.0, 0.5, 2.0);
const std::vector<SensitivityOf> all_linear_sensitivities = {
    wrt_parameter("omega"), wrt_parameter("lambda"), wrt_initial_value("y"),
        wrt_initial_value("v"),
    wrt_initial_value("w")};
// <<Evaluate the closed-form solution and sensitivities in 200 bits>>
#line 1917 "lit/sundials.nw"
struct Exact {
    std::array<Big, 3> x;
    std::array<std::array<Big, 3>, 5> s;    // s[j][i] = d x_i / d (omega, lambda, y0, v0, w0)_j
};
Exact exact_linear(double t_) {
    const Big t(t_), w(2.0), lam(0.5), y0(linear_x0(0)), v0(linear_x0(1)), w0(linear_x0(2)),
        zero(0.0);
    const Big c = cos(w * t), s = sin(w * t), e = exp(-(lam * t));
    Exact r;
    r.x = {y0 * c + v0 * s / w, -(y0 * w * s) + v0 * c, w0 * e};
    r.s[0] = {-(y0 * t * s) - v0 * s / (w * w) + v0 * t * c / w,
        -(y0 * s) - y0 * w * t * c - v0 * t * s, zero};
    r.s[1] = {zero, zero, -(t * w0 * e)};
    r.s[2] = {c, -(w * s), zero};
    r.s[3] = {s / w, c, zero};
    r.s[4] = {zero, zero, e};
    return r;
}
// <<Compare a value with its 200-bit reference relative to the tolerance>>
#line 1938 "lit/sundials.nw"
// The accepted global error: K steps of local errors of at most sqrt(N) (rtol (1 + scale) + atol).
double accepted_error(const Trajectory& tr, double scale, double rtol, double atol) {
    const double n = static_cast<double>(tr.state_names.size() * (1 + tr.sensitivity_labels.size()));
    return static_cast<double>(tr.stats.steps) * std::sqrt(n) * (rtol * (1.0 + scale) + atol);
}
// |value - ref| <= bound, evaluated in 200 bits
bool within(double value, const Big& ref, double bound) {
    return !(Big(bound) < verimob::test::abs(Big(value) - ref));
}
#line 1889 "lit/sundials.nw"
}  // namespace

// <<Test the derivatives the callbacks use>>
#line 1955 "lit/sundials.nw"
TEST_CASE("the AD derivatives of the right-hand side are the exact ones",
    "[sundials][linear][ad]") {
    const auto sys = linear_system();
    const Eigen::Vector3d x(0.3, -1.7, 2.5);
    for (int variant = 0; variant < 2; ++variant) {
        const auto sens = variant == 0 ? all_linear_sensitivities : std::vector<SensitivityOf>{wrt_parameter("lambda")};
        auto [resolved, seeded] = cvode_detail::resolve_sensitivities(sys, sens);
        const cvode_detail::Callbacks<decltype(sys)> cb{sys, 3, sys.nominal_parameters(),
            resolved, seeded,
                                                        {}, {}, 0.0, {}, 0.0, {}, {}};
        const Eigen::MatrixXd J = cvode_detail::jacobian_xp(cb, x, 0.7, true);
        Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(3, 3 + static_cast<int>(seeded.size()));
        expected(0, 1) = 1.0;
        expected(1, 0) = -4.0;
        expected(2, 2) = -0.5;
        if (variant == 0) { expected(1, 3) = -2.0 * 2.0 * x(0); expected(2, 4) = -x(2); }
        else expected(2, 3) = -x(2);
        CHECK((J - expected).norm() <= 1e-15 * expected.norm());
        CHECK(cvode_detail::jacobian_xp(cb, x, 0.7, false).cols() == 3);
    }
}
// <<Test the states of the linear system against the closed form>>
#line 1984 "lit/sundials.nw"
TEST_CASE("Adams and BDF follow the closed-form solution of x' = A x", "[sundials][linear]") {
    const auto sys = linear_system();
    struct Run { Method m; JacobianSource j; Iteration it; };
    for (const Run run : {Run{Method::Adams, JacobianSource::AD, Iteration::Newton},
                          Run{Method::Adams, JacobianSource::DifferenceQuotient,
                              Iteration::Newton},
                          Run{Method::BDF, JacobianSource::AD, Iteration::Newton},
                          Run{Method::BDF, JacobianSource::DifferenceQuotient, Iteration::Newton},
                          Run{Method::Adams, JacobianSource::AD, Iteration::FixedPoint}}) {
        for (double tol : {1e-6, 1e-10}) {
            CvodeSettings s;
            s.method = run.m; s.jacobian = run.j; s.iteration = run.it; s.rtol = s.atol = tol;
            INFO("method " << int(run.m) << " jacobian " << int(run.j) << " iteration " << int(run.it) << " tol " << tol);
            const Trajectory tr = integrate(sys, linear_x0, 0.0,
                Output::at(time_grid(0.0, 5.0, 20)), s);
            REQUIRE(tr.t.size() == 21);
            const double bound = accepted_error(tr, 2.1, tol, tol);     // |x| <= 2.1 on [0, 5]
            for (std::size_t k = 0; k < tr.t.size(); ++k) {
                const Exact ex = exact_linear(tr.t[k]);
                for (int i = 0; i < 3; ++i) CHECK(within(tr.x[k](i), ex.x[i], bound));
            }
            if (run.it == Iteration::FixedPoint) CHECK(tr.stats.jacobian_evals == 0);
            else if (run.j == JacobianSource::AD) {
                CHECK(tr.stats.jacobian_evals > 0);
                CHECK(tr.stats.rhs_evals_for_jacobian == 0);
            } else {
                CHECK(tr.stats.rhs_evals_for_jacobian == 3 * tr.stats.jacobian_evals);
            }
        }
    }
}
// <<Test the sensitivities of the linear system against the closed form>>
#line 2018 "lit/sundials.nw"
TEST_CASE("forward sensitivities of x' = A x agree with the closed form",
    "[sundials][linear][sensitivity]") {
    const auto sys = linear_system();
    for (Method m : {Method::Adams, Method::BDF}) {
        CvodeSettings s;
        s.method = m; s.rtol = s.atol = 1e-10;
        const Trajectory tr = integrate(sys, linear_x0, 0.0, Output::at(time_grid(0.0, 5.0, 20)), s,
                                        all_linear_sensitivities);
        REQUIRE(tr.s.size() == tr.t.size());
        CHECK(tr.sensitivity_labels == std::vector<std::string>{"omega", "lambda", "y_0", "v_0",
            "w_0"});
        CHECK(tr.stats.sensitivity_rhs_evals > 0);
        const double bound = accepted_error(tr, 14.0, s.rtol, s.atol);  // |s| <= 14 on [0, 5]
        for (std::size_t k = 0; k < tr.t.size(); ++k) {
            const Exact ex = exact_linear(tr.t[k]);
            for (int j = 0; j < 5; ++j)
                for (int i = 0; i < 3; ++i) {
                    INFO("method " << int(m) << " t = " << tr.t[k] << " d x" << i << "/d p" << j << " = "
                                   << tr.s[k](i, j) << ", exact " << ex.s[j][i].str(17));
                    CHECK(within(tr.s[k](i, j), ex.s[j][i], bound));
                }
        }
    }
}
// <<Test the every-step and dense outputs>>
#line 2049 "lit/sundials.nw"
TEST_CASE("every-step output lists the steps, dense output interpolates them",
    "[sundials][linear][dense]") {
    const auto sys = linear_system();
    CvodeSettings s;
    s.rtol = s.atol = 1e-10;
    s.dense = true;
    const Trajectory steps = integrate(sys, linear_x0, 0.0, Output::every_step(5.0), s,
        all_linear_sensitivities);
    CHECK(steps.t.size() == static_cast<std::size_t>(steps.stats.steps) + 1);
    CHECK(steps.t.front() == 0.0);
    CHECK(steps.t.back() == 5.0);
    for (std::size_t k = 1; k < steps.t.size(); ++k) CHECK(steps.t[k] > steps.t[k - 1]);
    REQUIRE(steps.dense.size() == static_cast<std::size_t>(steps.stats.steps));
    const double bound = accepted_error(steps, 14.0, s.rtol, s.atol);
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(0.0, 5.0);
    for (int r = 0; r < 300; ++r) {
        const double t = u(rng);
        const Exact ex = exact_linear(t);
        const Eigen::VectorXd x = steps.dense.state(t);
        const Eigen::MatrixXd S = steps.dense.sensitivity(t);
        for (int i = 0; i < 3; ++i) {
            CHECK(within(x(i), ex.x[i], bound));
            for (int j = 0; j < 5; ++j) CHECK(within(S(i, j), ex.s[j][i], bound));
        }
    }
    for (std::size_t k = 0; k < steps.t.size(); k += 7) {           // at the steps: the step values
        CHECK((steps.dense.state(steps.t[k]) - steps.x[k]).norm() <= 1e-13 * (1.0 + steps.x[k].norm()));
        CHECK((steps.dense.sensitivity(steps.t[k]) - steps.s[k]).norm() <= 1e-13 * (1.0 + steps.s[k].norm()));
    }
    CHECK_THROWS_AS(steps.dense.state(5.5), IntegrationSetupError);
    CHECK_THROWS_AS(steps.dense.state(-0.1), IntegrationSetupError);
    const Trajectory plain = integrate(sys, linear_x0, 0.0, Output::at({5.0}), CvodeSettings{});
    CHECK(plain.dense.empty());
    CHECK_THROWS_WITH(plain.dense.state(1.0), Catch::Matchers::Contains("CvodeSettings::dense"));
}
// <<Test the reference uncertainty of a decay>>
#line 2095 "lit/sundials.nw"
TEST_CASE("the reference uncertainty is the first-order spread",
    "[sundials][linear][uncertainty]") {
    const auto sys = linear_system();
    CvodeSettings s;
    s.rtol = s.atol = 1e-11;
    const Trajectory tr = integrate(sys, linear_x0, 0.0, Output::at(time_grid(0.0, 4.0, 8)), s,
                                    {wrt_parameter("lambda")});
    const Interval lam("[0.49, 0.51]");
    for (std::size_t k = 1; k < tr.t.size(); ++k) {
        const double t = tr.t[k];
        const Interval u = reference_uncertainty(tr, k, 2, {lam});
        CHECK(width(u) == Approx(std::fabs(tr.s[k](2, 0)) * width(lam)).epsilon(1e-9));
        const Interval lin = linearized_range(tr, k, 2, {lam});
        const double lo = 2.0 * std::exp(-0.51 * t), hi = 2.0 * std::exp(-0.49 * t);
        const double second_order = 0.5 * t * t * hi * 0.01 * 0.01;
        CHECK(std::fabs(lin.lower() - lo) <= second_order + 1e-9);
        CHECK(std::fabs(lin.upper() - hi) <= second_order + 1e-9);
    }
    CHECK_THROWS_AS(reference_uncertainty(tr, 1, 2, {lam, lam}), IntegrationSetupError);
}
