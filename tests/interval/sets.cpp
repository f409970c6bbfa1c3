// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 3037 "lit/interval.nw"
#include <random>
#include "verimob/interval.hpp"
#include "../support/prelude.hpp"

TEST_CASE("measures bound the exact quantities", "[interval][sets]") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1e6, 1e6), e(-14.0, 3.0);
    for (int i = 0; i < 5000; ++i) {
        const double a = u(rng), b = a + std::pow(10.0, e(rng));
        const Interval x(a, b);
        CHECK(cmp(Big(width(x)), Big(b) - Big(a)) >= 0);                  // width rounded up
        const double m = mid(x), r = rad(x);
        CHECK(contains(x, m));
        CHECK(cmp(Big(m) - Big(r), Big(a)) <= 0);                           // [m - r, m + r] covers x
        CHECK(cmp(Big(m) + Big(r), Big(b)) >= 0);
        CHECK(r <= width(x));
    }
    CHECK(mag(Interval(-3.0, 2.0)) == 3.0);
    CHECK(mig(Interval(-3.0, 2.0)) == 0.0);
    CHECK(mig(Interval(-3.0, -2.0)) == 2.0);
}

TEST_CASE("hull, intersection, inclusion and bisection", "[interval][sets]") {
    const Interval a(0.0, 2.0), b(1.0, 3.0), c(5.0, 6.0);
    CHECK(hull(a, c) == Interval(0.0, 6.0));
    CHECK(*intersect(a, b) == Interval(1.0, 2.0));
    CHECK_FALSE(intersect(a, c).has_value());
    CHECK(subset(Interval(1.0, 2.0), a));
    CHECK_FALSE(interior(Interval(1.0, 2.0), a));          // touches the upper bound
    CHECK(interior(Interval(0.5, 1.5), a));
    const auto [l, r] = bisect(Interval(-1.0, 3.0));
    CHECK(l == Interval(-1.0, 1.0));
    CHECK(r == Interval(1.0, 3.0));
    CHECK(hull(l, r) == Interval(-1.0, 3.0));
}
