// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 1055 "lit/interval.nw"
#include <catch2/catch.hpp>
#include <cfenv>
#include "verimob/interval.hpp"
#include "../support/big.hpp"
using namespace verimob;
using verimob::test::Big;

TEST_CASE("[1,1]/[3,3] is rounded outward and encloses 1/3", "[interval][rounding]") {
    const Interval q = Interval(1.0) / Interval(3.0);
    CHECK(q.lower() < q.upper());
    const Big third = Big(1.0) / Big(3.0);
    CHECK(verimob::test::inside(third, q.lower(), q.upper()));
    CHECK(std::nextafter(q.lower(), 1.0) == q.upper());   // tightest: one ulp wide
}

TEST_CASE("the build honours the rounding mode (-frounding-math canary)", "[interval][rounding]") {
    namespace bi = boost::numeric::interval_lib;
    using Opp = boost::numeric::interval<
        double, bi::policies<bi::save_state<bi::rounded_arith_opp<double>>, bi::checking_base<double>>>;
    const Opp q = Opp(1.0) / Opp(3.0);
    CHECK(q.lower() < q.upper());
    CHECK(verimob::test::inside(Big(1.0) / Big(3.0), q.lower(), q.upper()));
}

TEST_CASE("ten thousand sums of 0.1 enclose the exact sums", "[interval][rounding]") {
    Interval s_dec(0.0), s_dbl(0.0);
    double plain = 0.0;
    const Interval tenth("0.1");
    for (int i = 0; i < 10000; ++i) { s_dec += tenth; s_dbl += 0.1; plain += 0.1; }
    CHECK(contains(s_dec, 1000.0));
    CHECK_FALSE(plain == 1000.0);                          // round-to-nearest drifts
    const Big exact = Big(0.1) * Big(10000.0);             // 10^4 * fl(0.1), exact
    CHECK(verimob::test::inside(exact, s_dbl.lower(), s_dbl.upper()));
    CHECK(s_dbl.lower() < s_dbl.upper());
}

TEST_CASE("interval operations restore the caller's rounding mode", "[interval][rounding]") {
    const Interval a(1.0, 2.0), b(3.0, 5.0);
    (void)(a / b + a * b - sin(a));
    CHECK(std::fegetround() == FE_TONEAREST);
}
