// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 2322 "lit/sundials.nw"
#include <catch2/catch.hpp>
#include <limits>
#include "verimob/sundials_models.hpp"
#include "../support/sundials_pendulum.hpp"
using namespace verimob;
using Catch::Matchers::Contains;

// The value of a double or of an F<double>, for the branches of the test models.
template <class U> double value_of(const U& u) {
    if constexpr (std::is_same_v<U, double>) return u;
    else return u.x();
}
// Integrate the explicit pendulum to t = 1 with the default settings changed by `change`.
template <class Change> auto run(Change change) {
    CvodeSettings s;
    change(s);
    return integrate(verimob::test::explicit_pendulum(), verimob::test::pendulum_x0(), 0.0, Output::at({1.0}), s);
}

// <<Test that bad settings are refused before integration>>
#line 2399 "lit/sundials.nw"
TEST_CASE("bad tolerances and limits are refused before integration", "[sundials][errors]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(run([](auto& s) { s.rtol = -1e-8; }), Contains("rtol = -1e-08"));
    CHECK_THROWS_WITH(run([&](auto& s) { s.rtol = nan; }), Contains("rtol = nan"));
    CHECK_THROWS_WITH(run([](auto& s) { s.rtol = 1.0; }), Contains("rtol"));
    CHECK_THROWS_WITH(run([](auto& s) { s.rtol = 1e-20; }), Contains("below 1e-15"));
    CHECK_THROWS_WITH(run([](auto& s) { s.atol = 0.0; }),
        Contains("atol = 0") && Contains("positive"));
    CHECK_THROWS_WITH(run([](auto& s) { s.atol = HUGE_VAL; }), Contains("atol = inf"));
    CHECK_THROWS_WITH(run([](auto& s) { s.max_steps = 0; }), Contains("max_steps"));
    CHECK_THROWS_WITH(run([](auto& s) { s.max_order = 13; }), Contains("max_order = 13"));
    CHECK_THROWS_WITH(run([](auto& s) { s.method = Method::BDF; s.max_order = 6; }),
        Contains("[0, 5]"));
    CHECK_THROWS_WITH(run([](auto& s) { s.min_step = 0.1; s.max_step = 0.01; }),
        Contains("min_step"));
    CHECK_THROWS_WITH(run([](auto& s) { s.max_error_test_failures = 0; }),
        Contains("max_error_test_failures"));
    CHECK_THROWS_AS(run([](auto& s) { s.rtol = -1.0; }), IntegrationSetupError);
    CHECK_NOTHROW(run([](auto& s) { s.rtol = 0.0; s.atol = 1e-8; }));     // pure absolute control is fine
}
// <<Test that every limit of CVODE out of its range is refused by name>>
#line 2353 "lit/sundials.nw"
TEST_CASE("every limit of CVODE out of its range is refused by name", "[sundials][errors]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(run([](auto& s) { s.max_steps = -5; }), Contains("max_steps = -5"));
    CHECK_THROWS_WITH(run([](auto& s) { s.max_order = -1; }), Contains("max_order = -1"));
    CHECK_THROWS_WITH(run([](auto& s) { s.max_step = -0.1; }), Contains("max_step = -0.1") && Contains("negative"));
    CHECK_THROWS_WITH(run([](auto& s) { s.min_step = -0.1; }), Contains("min_step = -0.1") && Contains("negative"));
    CHECK_THROWS_WITH(run([&](auto& s) { s.max_step = nan; }), Contains("max_step = nan"));
    CHECK_THROWS_WITH(run([](auto& s) { s.min_step = HUGE_VAL; }), Contains("min_step = inf"));
    CHECK_THROWS_WITH(run([](auto& s) { s.min_step = 0.1; s.max_step = 0.01; }),
        Contains("min_step = 0.1 exceeds max_step = 0.01"));
    CHECK_THROWS_WITH(run([](auto& s) { s.max_error_test_failures = -2; }),
        Contains("max_error_test_failures = -2"));
    CHECK_THROWS_WITH(run([](auto& s) { s.method = static_cast<Method>(7); }), Contains("method"));
    CHECK_THROWS_WITH(run([](auto& s) { s.jacobian = static_cast<JacobianSource>(7); }), Contains("jacobian"));
    CHECK_THROWS_WITH(run([](auto& s) { s.iteration = static_cast<Iteration>(7); }), Contains("iteration"));
    CHECK_NOTHROW(run([](auto& s) { s.min_step = 1e-12; s.max_step = 0.0; }));   // 0: no upper bound
    CHECK_NOTHROW(run([](auto& s) { s.method = Method::BDF; s.max_order = 5; }));
}
// <<Test that bad output times and initial states are refused>>
#line 2422 "lit/sundials.nw"
TEST_CASE("bad output times, initial states and names are refused", "[sundials][errors]") {
    const auto sys = verimob::test::explicit_pendulum();
    const auto x0 = verimob::test::pendulum_x0();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto at = [&](std::vector<double> t) { return integrate(sys, x0, 0.0,
        Output::at(std::move(t))); };
    CHECK_THROWS_WITH(at({}), Contains("empty"));
    CHECK_THROWS_WITH(at({0.5, nan}), Contains("t[1] = nan") && Contains("not finite"));
    CHECK_THROWS_WITH(at({1.0, 0.5}), Contains("t[1] = 0.5") && Contains("increase strictly"));
    CHECK_THROWS_WITH(at({1.0, 1.0}), Contains("increase strictly"));
    CHECK_THROWS_WITH(at({-1.0, 1.0}), Contains("t[0] = -1") && Contains("before t0"));
    CHECK_THROWS_WITH(at({0.0}), Contains("after t0"));
    CHECK_THROWS_WITH(integrate(sys, x0, 0.0, Output::every_step(0.0)), Contains("after t0"));
    CHECK_THROWS_WITH(integrate(sys, x0, HUGE_VAL, Output::at({1.0})), Contains("t0 = inf"));
    CHECK_THROWS_WITH(integrate(sys, Eigen::VectorXd::Zero(3), 0.0, Output::at({1.0})),
        Contains("3 components"));
    Eigen::VectorXd bad = x0;
    bad(2) = nan;
    CHECK_THROWS_WITH(integrate(sys, bad, 0.0, Output::at({1.0})),
        Contains("component 2 is nan"));
    CHECK_THROWS_WITH(integrate(sys, x0, 0.0, Output::at({1.0}), {}, {wrt_parameter("m3")}),
                      Contains("no parameter named m3") && Contains("m1, m2, l1, l2, g"));
    CHECK_THROWS_WITH(integrate(sys, x0, 0.0, Output::at({1.0}), {}, {wrt_initial_value("psi3")}),
                      Contains("no state named psi3"));
    CHECK_THROWS_WITH(integrate(sys, x0, 0.0, Output::at({1.0}), {},
        {wrt_parameter("m1"), wrt_parameter("m1")}),
                      Contains("m1 asked for twice"));
    CHECK_THROWS_WITH(ode_system(verimob::test::ExplicitPendulum{}, {"a", "a", "b", "c"}, {}),
        Contains("name a used twice"));
    CHECK_NOTHROW(at({0.0,
        1.0}));                                            // t0 itself may be an output
}
// <<Test that bad time grids are refused>>
#line 2377 "lit/sundials.nw"
TEST_CASE("time grids need n >= 1, finite increasing ends and distinct times", "[sundials][errors]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(time_grid(0.0, 1.0, -3), IntegrationSetupError);
    CHECK_THROWS_WITH(time_grid(0.0, 1.0, -3), Contains("n = -3"));
    CHECK_THROWS_WITH(time_grid(0.0, 1.0, 0), Contains("n = 0") && Contains("at least 1"));
    CHECK_THROWS_WITH(time_grid(nan, 1.0, 4), Contains("a = nan"));
    CHECK_THROWS_WITH(time_grid(0.0, HUGE_VAL, 4), Contains("b = inf"));
    CHECK_THROWS_WITH(time_grid(1.0, 1.0, 4), Contains("b = 1") && Contains("after a = 1"));
    CHECK_THROWS_WITH(time_grid(2.0, 1.0, 4), Contains("after a = 2"));
    CHECK_THROWS_WITH(time_grid(1.0, std::nextafter(1.0, 2.0), 4), Contains("increase strictly"));
    CHECK_THROWS_WITH(time_grid(-1e308, 1e308, 4), Contains("b - a"));
    const std::vector<double> g = time_grid(0.0, 1.0, 4);
    CHECK(g == std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0});
    const std::vector<double> h = time_grid(0.1, 0.7, 3);
    REQUIRE(h.size() == 4);
    CHECK((h.front() == 0.1 && h.back() == 0.7));
    CHECK(time_grid(0.0, 5.0, 1) == std::vector<double>{0.0, 5.0});
}
// <<Test that CVODE's failures become exceptions with the time reached>>
#line 2467 "lit/sundials.nw"
TEST_CASE("too much work is reported with the time reached", "[sundials][errors]") {
    CvodeSettings s;
    s.rtol = s.atol = 1e-12;
    s.max_steps = 20;
    try {
        integrate(verimob::test::explicit_pendulum(), verimob::test::pendulum_x0(), 0.0,
            Output::at({10.0}), s);
        FAIL("no exception");
    } catch (const IntegrationError& e) {
        CHECK(e.flag() == CV_TOO_MUCH_WORK);
        CHECK(e.flag_name() == "CV_TOO_MUCH_WORK");
        CHECK(e.t_reached() > 0.0);
        CHECK(e.t_reached() < 1.0);
        CHECK_THAT(e.what(),
            Contains("CV_TOO_MUCH_WORK") && Contains("20 steps") && Contains("at t = "));
    }
}

TEST_CASE("repeated error test failures are reported with SUNDIALS' message",
    "[sundials][errors]") {
    const auto jump = ode_system([](const auto& x, const auto& t) {
        auto f = x;
        f(0) = value_of(t) < 0.5 ? 0.0 : 1.0;
        return f;
    }, {"x"});
    CvodeSettings s;
    s.rtol = s.atol = 1e-10;
    s.max_error_test_failures = 1;
    try {
        integrate(jump, Eigen::VectorXd::Zero(1), 0.0, Output::at({1.0}), s);
        FAIL("no exception");
    } catch (const IntegrationError& e) {
        CHECK(e.flag_name() == "CV_ERR_FAILURE");
        CHECK(e.t_reached() <= 0.5);
        CHECK_THAT(e.what(), Contains("error test failed") && Contains("CV_ERR_FAILURE"));
    }
}

TEST_CASE("a singular mass matrix stops the integration with the model's message",
    "[sundials][errors]") {
    const auto shrinking = ode_system([](const auto& x, const auto&) {
        const auto mass = 1.0 - x(0);
        if (!(value_of(mass) > 0.0)) throw std::domain_error("singular mass matrix: M(q) = 1 - q vanishes");
        auto f = x;
        f(0) = x(1);
        f(1) = 0.0 * x(1) / mass;
        return f;
    }, {"q", "qd"});
    CvodeSettings s;
    s.max_step = 0.01;
    try {
        integrate(shrinking, Eigen::Vector2d(0.0, 1.0), 0.0, Output::at({2.0}), s);
        FAIL("no exception");
    } catch (const IntegrationError& e) {
        CHECK(e.t_reached() > 0.97);
        CHECK(e.t_reached() <= 1.0);
        CHECK(e.flag() < 0);
        CHECK_THAT(e.what(),
            Contains("singular mass matrix") && Contains("the right-hand side threw") &&
                                 Contains(e.flag_name()) && Contains("SUNDIALS says"));
        CHECK_THROWS_AS(std::rethrow_exception(e.cause()), std::domain_error);
    }
}

TEST_CASE("a singular mass matrix of transmission elements is reported at the start",
    "[sundials][errors]") {
    DoublePendulumParams flat;
    flat.l2 = Interval(0.0);                               // the second mass sits on the joint: M22 = 0
    for (int variant = 0; variant < 2; ++variant) {
        try {
            if (variant == 0) integrate(ode_system(ModelFamily<DoublePendulum,
                DoublePendulumParams>(flat)),
                                        verimob::test::pendulum_x0(), 0.0, Output::at({1.0}));
            else integrate(double_pendulum_system(flat), verimob::test::pendulum_x0(), 0.0,
                Output::at({1.0}));
            FAIL("no exception");
        } catch (const IntegrationError& e) {
            CHECK(e.t_reached() == 0.0);
            CHECK_THAT(e.what(),
                Contains("mass matrix is not certainly positive definite") && Contains("at t = 0"));
            CHECK_THROWS_AS(std::rethrow_exception(e.cause()), MechanicsError);
        }
    }
}

TEST_CASE("a right-hand side that turns NaN is reported as such", "[sundials][errors]") {
    const auto nan_after = ode_system([](const auto& x, const auto& t) {
        auto f = x;
        f(0) = value_of(t) > 0.5 ? std::numeric_limits<double>::quiet_NaN() : -x(0);
        return f;
    }, {"x"});
    try {
        integrate(nan_after, Eigen::VectorXd::Ones(1), 0.0, Output::at({1.0}));
        FAIL("no exception");
    } catch (const IntegrationError& e) {
        CHECK(e.t_reached() <= 0.5);
        CHECK(e.t_reached() > 0.4);
        CHECK_THAT(e.what(), Contains("non-finite value"));
    }
}
