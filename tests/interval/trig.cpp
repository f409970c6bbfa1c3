// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 2633 "lit/interval.nw"
#include <cfenv>
#include <random>
#include <vector>
#include "verimob/interval.hpp"
#include "../support/prelude.hpp"

namespace {
// <<Check the fast bounds at a point against 200 bits and against MPFR>>
#line 2651 "lit/interval.nw"
using verimob::detail::SineBounds;
using verimob::detail::sine_bounds_fast;

// MPFR's tightest double bounds of sin x (q = 0) or cos x (q = 1)
std::pair<double, double> mpfr_bounds(double x, int q) {
    mpfr_t a, r;
    mpfr_init2(a, 53); mpfr_init2(r, 53);
    mpfr_set_d(a, x, MPFR_RNDN);
    const auto f = q == 0 ? mpfr_sin : mpfr_cos;
    f(r, a, MPFR_RNDD); const double lo = mpfr_get_d(r, MPFR_RNDD);
    f(r, a, MPFR_RNDU); const double hi = mpfr_get_d(r, MPFR_RNDU);
    mpfr_clear(a); mpfr_clear(r);
    return {lo, hi};
}

// ceil(2x/pi), floor(2x/pi) and the distance of x to the nearest multiple of pi/2, in 200 bits
struct Placement { long long above, below; double distance; };
Placement placement(double x) {
    const Big half_pi = verimob::test::big_pi() / Big(2.0), q = Big(x) / half_pi;
    Big up, down, nearest;
    mpfr_ceil(up.get(), q.get());
    mpfr_floor(down.get(), q.get());
    mpfr_round(nearest.get(), q.get());
    return {static_cast<long long>(up.to_double()), static_cast<long long>(down.to_double()),
            std::fabs((Big(x) - nearest * half_pi).to_double())};
}

struct PointTally {
    long checked = 0, misses = 0, loose = 0, misplaced = 0;
    double first_bad = 0.0;
    void check(double x, int q, int terms = verimob::detail::TrigConstants::terms) {
        const SineBounds b = sine_bounds_fast(x, q, terms);
        const Big v = q == 0 ? sin(Big(x)) : cos(Big(x));
        ++checked;
        const Placement p = placement(x);
        if (!verimob::test::inside(v, b.lo, b.hi) || !b.placed || b.above > p.above || b.below < p.below) {
            if (misses++ == 0) first_bad = x;
            return;
        }
        if (b.above != p.above || b.below != p.below) ++misplaced;  // true, but not tight
        const auto [lo, hi] = mpfr_bounds(x, q);
        const double ulps = p.distance >= 0x1p-7 ? 3.0 : 5.0;     // one rounding of r, or three
        const Big budget = Big(ulps * 0x1p-52) * verimob::test::abs(v) + Big(0x1p-1072);
        if (cmp(Big(lo) - Big(b.lo), budget) > 0 || cmp(Big(b.hi) - Big(hi), budget) > 0)
            if (loose++ == 0 && misses == 0) first_bad = x;
    }
};
#define CHECK_TALLY(t)                                                            \
    do {                                                                          \
        INFO("first failure at x = " << std::hexfloat << (t).first_bad);          \
        CHECK((t).misses == 0);                                                   \
        CHECK((t).loose == 0);                                                    \
        CHECK((t).misplaced == 0);                                                \
    } while (0)
#line 2641 "lit/interval.nw"
}  // namespace

// <<Test the fast bounds at random points of several ranges>>
#line 2712 "lit/interval.nw"
TEST_CASE("the fast sine and cosine enclose their 200-bit values within the error budget", "[interval][trig]") {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), expo(-1070.0, -3.0);
    struct Range { const char* name; std::function<double()> draw; };
    const std::vector<Range> ranges = {
        {"tiny", [&] { return std::copysign(std::exp2(expo(rng)), unit(rng)); }},
        {"[-4, 4]", [&] { return 4.0 * unit(rng); }},
        {"[-1e3, 1e3]", [&] { return 1e3 * unit(rng); }},
        {"[-2^20, 2^20]", [&] { return 0x1p20 * unit(rng); }},
    };
    for (const auto& r : ranges) {
        INFO("range " << r.name);
        PointTally t;
        for (int i = 0; i < 10000; ++i) {
            const double x = r.draw();
            t.check(x, 0);
            t.check(x, 1);
        }
        CHECK(t.checked == 20000);
        CHECK_TALLY(t);
    }
}
// <<Test the fast bounds at the hardest arguments below the bound>>
#line 2746 "lit/interval.nw"
TEST_CASE("the fast sine and cosine are tight at the hardest arguments below 2^20", "[interval][trig]") {
    const Big quarter_pi = verimob::test::big_pi() / Big(4.0);
    struct Hard { double x, r, rel; };
    std::vector<Hard> hard;
    const long k_max = static_cast<long>(0x1p20 * 2.0 / M_PI);
    double closest = 1.0;
    Big multiple, dist;
    for (long k = 1; k <= k_max; ++k) {                    // multiples k pi/2 = 2k pi/4
        mpfr_mul_si(multiple.get(), quarter_pi.get(), 2 * k, MPFR_RNDN);
        const double x = multiple.to_double();
        mpfr_sub_d(dist.get(), multiple.get(), x, MPFR_RNDN);
        const double r = std::fabs(dist.to_double());
        closest = std::min(closest, r);
        hard.push_back({x, r, r / x});
    }
    CHECK(closest > 0x1p-62);                              // the premise of the analysis
    const auto& c = verimob::detail::trig_constants();
    const Big parts = Big(c.p[0]) + Big(c.p[1]) + Big(c.p[2]);
    CHECK(verimob::test::inside(Big(2.0) * quarter_pi - parts, c.tau_lo, c.tau_hi));
    CHECK(std::fabs(c.p[1]) < 0x1p-33);
    for (double p : c.p) {                                 // 32 bits: p 2^(32 - e) is an integer
        int e = 0;
        std::frexp(p, &e);
        const double scaled = std::ldexp(p, 32 - e);
        CHECK(scaled == std::floor(scaled));
    }
    std::vector<double> points;
    const auto take = [&](auto key) {
        std::partial_sort(hard.begin(), hard.begin() + 64, hard.end(),
                          [&](const Hard& a, const Hard& b) { return key(a) < key(b); });
        for (int i = 0; i < 64; ++i) points.push_back(hard[i].x);
    };
    take([](const Hard& h) { return h.r; });
    take([](const Hard& h) { return h.rel; });
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<long> odd(0, k_max);
    for (long j = 0; j < 6000; ++j) {                      // odd multiples of pi/4
        const long k = 2 * (j < 3000 ? j : odd(rng)) + 1;
        mpfr_mul_si(multiple.get(), quarter_pi.get(), k, MPFR_RNDN);
        points.push_back(multiple.to_double());
    }
    PointTally t;
    for (double x0 : points)
        for (double x : {x0, std::nextafter(x0, 0.0), std::nextafter(std::nextafter(x0, 0.0), 0.0),
                         std::nextafter(x0, HUGE_VAL), std::nextafter(std::nextafter(x0, HUGE_VAL), HUGE_VAL)})
            for (double sx : {x, -x}) {
                t.check(sx, 0);
                t.check(sx, 1);
            }
    CHECK(t.checked == 20 * static_cast<long>(points.size()));
    CHECK_TALLY(t);
}
// <<Test that the remainder is what makes a short polynomial true>>
#line 2807 "lit/interval.nw"
TEST_CASE("the remainder makes a three-term Taylor polynomial an enclosure", "[interval][trig]") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    PointTally t;
    double widest = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const double x = u(rng);
        for (int q : {0, 1}) {
            t.check(x, q, 3);
            const SineBounds b = sine_bounds_fast(x, q, 3);
            widest = std::max(widest, b.hi - b.lo);
        }
    }
    CHECK(t.misses == 0);
    CHECK(t.loose > 0);                                    // far outside the budget of nine terms
    CHECK(widest > 1e-5);
}
// <<Test the extrema of intervals found from the reduction>>
#line 2838 "lit/interval.nw"
TEST_CASE("sine and cosine of intervals find their extrema from the reduction", "[interval][trig]") {
    const Big half_pi = verimob::test::big_pi() / Big(2.0);
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<long> small(-40, 40), large(-667000, 667000);
    std::uniform_real_distribution<double> expo(-30.0, 1.0);   // half-widths 1e-9 to 2
    int claimed = 0;
    for (int i = 0; i < 4000; ++i) {
        const long j = i % 2 ? small(rng) : large(rng);
        const Big g = Big(static_cast<double>(j)) * half_pi;
        const double gd = g.to_double();
        const double below = gd - std::exp2(expo(rng)), above = gd + std::exp2(expo(rng));
        const Interval x(below, above);
        REQUIRE(verimob::test::inside(g, x.lower(), x.upper()));
        for (int q : {0, 1}) {
            const Interval y = q == 0 ? sin(x) : cos(x);
            const auto f = [&](const Big& v) { return q == 0 ? sin(v) : cos(v); };
            for (double p : {x.lower(), x.upper(), gd}) CHECK(verimob::test::inside(f(Big(p)), y.lower(), y.upper()));
            const long residue = ((j + q) % 4 + 4) % 4;    // sin(j pi/2 + q pi/2) = 1, 0, -1, 0
            if (residue == 1) { CHECK(y.upper() == 1.0); ++claimed; }
            if (residue == 3) { CHECK(y.lower() == -1.0); ++claimed; }
        }
    }
    CHECK(claimed > 3000);
    CHECK(sin(Interval(-std::nextafter(M_PI / 2, HUGE_VAL), 1.0)).lower() == -1.0);   // > pi/2
}
// <<Test the switch to MPFR and the caller's rounding mode>>
#line 2871 "lit/interval.nw"
TEST_CASE("sine and cosine across the switch to MPFR at 2^20", "[interval][trig]") {
    std::vector<double> xs;
    for (double lo = 0x1p20, hi = 0x1p20; xs.size() < 40; lo = std::nextafter(lo, 0.0), hi = std::nextafter(hi, HUGE_VAL))
        for (double x : {lo, hi, -lo, -hi}) xs.push_back(x);
    PointTally t;
    for (double x : xs) {
        for (int q : {0, 1}) {
            const Interval y = q == 0 ? sin(Interval(x)) : cos(Interval(x));
            const Big v = q == 0 ? sin(Big(x)) : cos(Big(x));
            CHECK(verimob::test::inside(v, y.lower(), y.upper()));
            if (std::fabs(x) <= 0x1p20) t.check(x, q);
        }
    }
    CHECK_TALLY(t);
    for (double w : {1e-9, 1e-3, 1.0}) {
        const Interval x(0x1p20 - w, 0x1p20 + w);
        for (double p : {x.lower(), 0x1p20, x.upper()}) {
            CHECK(verimob::test::inside(sin(Big(p)), sin(x).lower(), sin(x).upper()));
            CHECK(verimob::test::inside(cos(Big(p)), cos(x).lower(), cos(x).upper()));
        }
    }
}

TEST_CASE("sine and cosine do not depend on the caller's rounding mode", "[interval][trig]") {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    for (int i = 0; i < 200; ++i) {
        const double c = u(rng);
        const Interval x(c, c + 1e-3 * std::fabs(u(rng)));
        const Interval s = sin(x), co = cos(x);
        for (int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
            std::fesetround(mode);
            const Interval s2 = sin(x), c2 = cos(x);
            std::fesetround(FE_TONEAREST);
            CHECK(s2 == s);
            CHECK(c2 == co);
        }
    }
}
