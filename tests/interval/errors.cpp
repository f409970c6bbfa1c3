// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 2986 "lit/interval.nw"
#include <catch2/catch.hpp>
#include <limits>
#include "verimob/interval.hpp"
using namespace verimob;
using Catch::Matchers::Contains;

TEST_CASE("invalid intervals are refused at construction", "[interval][errors]") {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = HUGE_VAL;
    CHECK_THROWS_WITH(Interval(2.0, 1.0), Contains("inverted"));
    CHECK_THROWS_WITH(Interval(nan, 1.0), Contains("NaN"));
    CHECK_THROWS_WITH(Interval(0.0, nan), Contains("NaN"));
    CHECK_THROWS_AS(Interval(nan), IntervalError);
    CHECK_THROWS_AS(Interval(inf), IntervalError);
    CHECK_THROWS_WITH(Interval(inf, inf), Contains("no real number"));
    CHECK_NOTHROW(Interval(0.0, inf));
    CHECK_THROWS_AS(Interval(1.0, 2.0) + nan, IntervalError);
}

TEST_CASE("functions outside their domain throw, naming the function", "[interval][errors]") {
    CHECK_THROWS_WITH(log(Interval(-1.0, 1.0)), Contains("log") && Contains("domain"));
    CHECK_THROWS_WITH(log(Interval(0.0, 1.0)), Contains("log"));
    CHECK_THROWS_WITH(sqrt(Interval(-1.0, 4.0)), Contains("sqrt"));
    CHECK_NOTHROW(sqrt(Interval(0.0, 4.0)));
    CHECK_THROWS_WITH(asin(Interval(0.0, 1.5)), Contains("asin"));
    CHECK_THROWS_WITH(acos(Interval(-1.5, 0.0)), Contains("acos"));
    CHECK_THROWS_WITH(pow(Interval(-1.0, 2.0), Interval(0.5)), Contains("pow"));
    CHECK_NOTHROW(pow(Interval(-1.0, 2.0), 2));
}

TEST_CASE("division by an interval containing zero throws", "[interval][errors]") {
    CHECK_THROWS_WITH(Interval(1.0, 2.0) / Interval(-1.0, 1.0), Contains("containing zero"));
    CHECK_THROWS_AS(Interval(1.0, 2.0) / Interval(0.0, 1.0), IntervalError);
    CHECK_THROWS_AS(1.0 / Interval(0.0), IntervalError);
    CHECK_THROWS_AS(pow(Interval(-1.0, 1.0), -2), IntervalError);
}

TEST_CASE("overflow from bounded operands throws instead of giving infinity", "[interval][errors]") {
    CHECK_THROWS_WITH(exp(Interval(1000.0)), Contains("overflow"));
    CHECK_THROWS_WITH(Interval(1e308) * Interval(10.0), Contains("overflow"));
    CHECK_THROWS_AS(Interval(1e308) + Interval(1e308), IntervalError);
    const Interval half_line(0.0, HUGE_VAL);             // explicit unbounded input is allowed
    CHECK((half_line + 1.0).upper() == HUGE_VAL);
    CHECK(Interval(0.0) * half_line == Interval(0.0));     // Boost treats a zero factor exactly
    CHECK(Interval(-1.0, 0.0) * half_line == Interval(-HUGE_VAL, 0.0));
    CHECK_THROWS_AS(mid(Interval::entire()), IntervalError);
}
