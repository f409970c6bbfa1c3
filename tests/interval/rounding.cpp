// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 2005 "lit/interval.nw"
#include <cfenv>
#include <random>
#if defined(__x86_64__) && defined(__SSE2_MATH__)
#include <xmmintrin.h>
#endif
#include "verimob/interval.hpp"
#include "../support/prelude.hpp"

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
#line 2062 "lit/interval.nw"
TEST_CASE("round-down and round-up of run-time operands are not merged", "[interval][rounding]") {
    volatile double one = 1.0, three = 3.0, ten = 10.0;   // values unknown to the compiler
    const Interval a(one), b(three), c(ten);
    const Interval q = a / b, p = c * q, s = q + p, d = c - q;
    for (const Interval* r : {&q, &p, &s, &d}) CHECK(r->lower() < r->upper());
    CHECK(verimob::test::inside(Big(1.0) / Big(3.0), q.lower(), q.upper()));
    CHECK(verimob::test::inside(Big(10.0) - Big(1.0) / Big(3.0), d.lower(), d.upper()));
    CHECK(sqrt(Interval(2.0)).lower() < sqrt(Interval(2.0)).upper());
}

TEST_CASE("products accumulated in a rounding scope equal add_product bit for bit", "[interval][rounding]") {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(-2.0, 2.0), e(-30.0, 30.0);
    auto draw = [&] {
        const double c = u(rng) * std::pow(2.0, e(rng)), w = std::abs(u(rng)) * std::pow(2.0, e(rng));
        return Interval(c - w, c + w);
    };
    for (int i = 0; i < 20000; ++i) {
        const Interval a0 = draw(), x = draw(), y = draw();
        Interval plain = a0, scoped = a0;
        add_product(plain, x, y);
        {
            const UpwardScope scope;
            scope.fma(scoped, x, y);
        }
        REQUIRE(plain == scoped);
        const Big lo = Big(a0.lower()) + Big(x.lower()) * Big(y.upper());   // one exact corner value
        CHECK(verimob::test::inside(lo, scoped.lower(), scoped.upper()));
        CHECK((a0 + x * y) == scoped);
    }
    CHECK(std::fegetround() == FE_TONEAREST);
    volatile double one = 1.0, three = 3.0;
    Interval acc(0.0);
    { const UpwardScope scope; scope.fma(acc, Interval(one), Interval(1.0) / Interval(three)); }
    CHECK(acc.lower() < acc.upper());                      // 1/3 is not a point
}

#if defined(__x86_64__) && defined(__SSE2_MATH__)
TEST_CASE("flush-to-zero set by the caller loses no enclosure", "[interval][rounding]") {
    const unsigned caller = _mm_getcsr();
    _mm_setcsr(caller | 0x8040u);                          // FTZ and DAZ, as -ffast-math sets them
    const Interval tiny = Interval(1e-300) * Interval(1e-10);        // exact product is subnormal
    const Interval sub = Interval(5e-324) * Interval(0.75);          // subnormal operand
    const unsigned after = _mm_getcsr();
    _mm_setcsr(caller);
    CHECK((after & 0x8040u) == 0x8040u);                   // the caller's bits are restored
    CHECK(tiny.upper() > 0.0);
    CHECK(verimob::test::inside(Big(1e-300) * Big(1e-10), tiny.lower(), tiny.upper()));
    CHECK(sub.upper() == 5e-324);
    CHECK(sub.lower() == 0.0);
}
#endif
