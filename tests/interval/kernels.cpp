// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 2133 "lit/interval.nw"
#include <cfenv>
#include <cstdio>
#include <random>
#include <string>
#include <vector>
#include "verimob/interval.hpp"
#include "../support/prelude.hpp"
#if defined(__x86_64__) && defined(__SSE2_MATH__)
#include <xmmintrin.h>

namespace {
// <<Draw operands over the whole range of doubles>>
#line 2158 "lit/interval.nw"
struct Pair { double x, y; };
std::vector<double> special_values() {
    const double m = std::numeric_limits<double>::min(), t = std::numeric_limits<double>::denorm_min(),
                 top = std::numeric_limits<double>::max();
    std::vector<double> v{0.0, t, 3 * t, m, m - t, top, HUGE_VAL, 1.0, 3.0, 0.1, 0x1p-537, 1e300};
    for (std::size_t i = 0, n = v.size(); i < n; ++i) v.push_back(-v[i]);
    return v;
}
double random_double(std::mt19937_64& rng) {                 // any bit pattern but NaN
    for (;;) {
        const double x = std::bit_cast<double>(rng());
        if (!std::isnan(x)) return x;
    }
}
std::vector<Pair> operand_pairs(std::uint64_t seed, int n) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(1.0, 2.0);
    std::uniform_int_distribution<int> e(-1074, 1023), pick(0, 5);
    const std::vector<double> s = special_values();
    std::vector<Pair> p;
    for (double a : s) for (double b : s) p.push_back({a, b});
    while (static_cast<int>(p.size()) < n) {
        const int kind = pick(rng);
        const double a = kind == 0 ? s[rng() % s.size()] : kind == 1 ? random_double(rng)
                                                                     : (rng() & 1 ? -1 : 1) * std::ldexp(u(rng), e(rng));
        const double b = random_double(rng) , c = std::ldexp(u(rng), e(rng) / 4);
        p.push_back({a, b});
        p.push_back({a, -a});                                        // exact cancellation
        p.push_back({a, std::nextafter(a, HUGE_VAL)});
        p.push_back({a, c});
        p.push_back({c, a});
    }
    return p;
}
// <<Evaluate the directed operations by fesetround>>
#line 2199 "lit/interval.nw"
constexpr int kOps = 11;
const char* const kNames[kOps] = {"add_down", "add_up", "sub_down", "sub_up", "mul_down", "mul_up",
                                  "div_down", "div_up", "sqrt_down", "sqrt_up", "median"};
[[gnu::noinline]] void reference(const std::vector<Pair>& p, std::vector<double>& out) {
    out.resize(p.size() * kOps);
    for (std::size_t i = 0; i < p.size(); ++i) {
        volatile double x = p[i].x, y = p[i].y, r;
        double* o = &out[i * kOps];
        for (int dir : {0, 1}) {
            std::fesetround(dir == 0 ? FE_DOWNWARD : FE_UPWARD);
            r = x + y; o[0 + dir] = r;
            r = x - y; o[2 + dir] = r;
            r = x * y; o[4 + dir] = r;
            r = x / y; o[6 + dir] = r;
            r = std::sqrt(x); o[8 + dir] = r;
        }
        std::fesetround(FE_TONEAREST);
        r = (x + y) / 2; o[10] = r;
    }
}
// <<Evaluate the directed operations by the rounding object>>
#line 2227 "lit/interval.nw"
using verimob::detail::MxcsrRounding;
[[gnu::noinline]] void by_object(const std::vector<Pair>& p, std::vector<double>& out, bool shared) {
    out.resize(p.size() * kOps);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double x = p[i].x, y = p[i].y;
        double* o = &out[i * kOps];
        if (shared) {
            MxcsrRounding r;
            o[0] = r.add_down(x, y); o[1] = r.add_up(x, y); o[2] = r.sub_down(x, y); o[3] = r.sub_up(x, y);
            o[4] = r.mul_down(x, y); o[5] = r.mul_up(x, y); o[6] = r.div_down(x, y); o[7] = r.div_up(x, y);
            o[10] = r.median(x, y); o[8] = r.sqrt_down(x); o[9] = r.sqrt_up(x);
        } else {
            o[0] = MxcsrRounding().add_down(x, y); o[1] = MxcsrRounding().add_up(x, y);
            o[2] = MxcsrRounding().sub_down(x, y); o[3] = MxcsrRounding().sub_up(x, y);
            o[4] = MxcsrRounding().mul_down(x, y); o[5] = MxcsrRounding().mul_up(x, y);
            o[6] = MxcsrRounding().div_down(x, y); o[7] = MxcsrRounding().div_up(x, y);
            o[8] = MxcsrRounding().sqrt_down(x); o[9] = MxcsrRounding().sqrt_up(x);
            o[10] = MxcsrRounding().median(x, y);
        }
    }
}
// <<Run a batch in a caller's rounding context>>
#line 2258 "lit/interval.nw"
constexpr int kContexts = 7;
const char* const kContextNames[kContexts] = {"nearest", "upward", "downward", "toward zero",
                                              "nearest, FTZ+DAZ", "upward, FTZ+DAZ", "UpwardScope"};
template <class Batch> void in_context(int context, Batch batch) {
    const unsigned saved = _mm_getcsr();
    if (context == 6) {
        const UpwardScope scope;
        batch();
        return;
    }
    constexpr unsigned rc[] = {0x0000u, 0x4000u, 0x2000u, 0x6000u, 0x0000u, 0x4000u};
    const unsigned w = (saved & ~0xE040u) | rc[context] | (context >= 4 ? 0x8040u : 0u);
    asm volatile("" ::: "memory");
    _mm_setcsr(w);
    asm volatile("" ::: "memory");
    batch();
    asm volatile("" ::: "memory");
    const unsigned after = _mm_getcsr();
    _mm_setcsr(saved);
    asm volatile("" ::: "memory");
    CHECK((after & ~0x3Fu) == (w & ~0x3Fu));                // control bits as the caller set them
}
// <<Compare two batches bit for bit>>
#line 2287 "lit/interval.nw"
bool same_bits(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
// the number of differences, and the first one described in message
long differences(const std::vector<Pair>& p, const std::vector<double>& ref, const std::vector<double>& got,
                 std::string& message) {
    long count = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
        if (same_bits(ref[i], got[i])) continue;
        if (count++ == 0) {
            char buf[200];
            std::snprintf(buf, sizeof buf, "%s(%a, %a): reference %a, object %a", kNames[i % kOps],
                          p[i / kOps].x, p[i / kOps].y, ref[i], got[i]);
            message = buf;
        }
    }
    return count;
}
#line 2149 "lit/interval.nw"
}  // namespace

// <<Test the directed operations against fesetround in every caller's context>>
#line 2308 "lit/interval.nw"
TEST_CASE("the rounding object rounds bit for bit as fesetround does, in every caller's context",
          "[interval][rounding][kernels]") {
    const std::vector<Pair> p = operand_pairs(2026, 40000);
    std::vector<double> ref, got;
    reference(p, ref);
    for (int context = 0; context < kContexts; ++context)
        for (bool shared : {true, false}) {
            in_context(context, [&] { by_object(p, got, shared); });
            std::string first;
            INFO("context " << kContextNames[context] << (shared ? ", one object" : ", one object each"));
            const long n = differences(p, ref, got, first);
            INFO(first);
            CHECK(n == 0);
        }
    CHECK(std::fegetround() == FE_TONEAREST);
}
// <<Test the endpoint products against fesetround>>
#line 2331 "lit/interval.nw"
TEST_CASE("the endpoint products equal the round-down and round-up formula bit for bit",
          "[interval][rounding][kernels]") {
    std::mt19937_64 rng(7);
    const std::vector<Pair> p = operand_pairs(7, 30000);
    long bad = 0;
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
        double v[6] = {p[i].x, p[i].y, p[i + 1].x, p[i + 1].y, p[i + 2].x, p[i + 2].y};
        bool finite = true;
        for (double& x : v) finite = finite && std::isfinite(x);
        if (!finite) continue;
        for (int k = 0; k < 6; k += 2) if (v[k + 1] < v[k]) std::swap(v[k], v[k + 1]);
        volatile double a = v[0], b = v[1], c = v[2], d = v[3], a0 = v[4], b0 = v[5], lo, hi;
        std::fesetround(FE_DOWNWARD);
        lo = a0 + std::min(std::min(a * c, a * d), std::min(b * c, b * d));
        std::fesetround(FE_UPWARD);
        hi = b0 + std::max(std::max(a * c, a * d), std::max(b * c, b * d));
        std::fesetround(FE_TONEAREST);
        for (int context : {0, 1, 4, 6}) {
            std::pair<double, double> r;
            in_context(context, [&] { r = MxcsrRounding().endpoint_products(v[0], v[1], v[2], v[3], v[4], v[5]); });
            if (!same_bits(r.first, lo) || !same_bits(r.second, hi)) {
                if (bad++ == 0)
                    FAIL_CHECK("endpoint products of [" << v[0] << ", " << v[1] << "] [" << v[2] << ", " << v[3]
                                                        << "] + [" << v[4] << ", " << v[5] << "] in context "
                                                        << kContextNames[context]);
            }
        }
    }
    CHECK(bad == 0);
}
// <<Test interval operations in every caller's context>>
#line 2370 "lit/interval.nw"
TEST_CASE("interval operations do not depend on the caller's rounding context", "[interval][rounding][kernels]") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    std::uniform_int_distribution<int> e(-1070, 1000);
    auto draw = [&] {
        const double a = u(rng) * std::ldexp(1.0, e(rng) / 2), b = u(rng) * std::ldexp(1.0, e(rng) / 2);
        return Interval(std::min(a, b), std::max(a, b));
    };
    auto evaluate = [](const Interval& x, const Interval& y, std::vector<Interval>& out) {
        auto attempt = [&](auto f) { try { out.push_back(f()); } catch (const IntervalError&) { out.push_back(Interval(-1.0)); } };
        attempt([&] { return x + y; });
        attempt([&] { return x - y; });
        attempt([&] { return x * y; });
        attempt([&] { return x / y; });
        attempt([&] { return sqr(x); });
        attempt([&] { return sqrt(abs(x)); });
        attempt([&] { return pow(x, 3); });
        attempt([&] { return pow(y, -2); });
        attempt([&] { Interval a = x; add_product(a, x, y); return a; });
        attempt([&] { return Interval(width(x), HUGE_VAL); });
    };
    std::vector<Interval> xs, ys, ref, got;
    for (int i = 0; i < 3000; ++i) { xs.push_back(draw()); ys.push_back(draw()); }
    xs.push_back(Interval::entire()); ys.push_back(Interval(1.0, HUGE_VAL));
    xs.push_back(Interval(-HUGE_VAL, 0.0)); ys.push_back(Interval(5e-324, 1e-300));
    for (std::size_t i = 0; i < xs.size(); ++i) evaluate(xs[i], ys[i], ref);
    for (int context = 1; context < kContexts; ++context) {
        got.clear();
        in_context(context, [&] { for (std::size_t i = 0; i < xs.size(); ++i) evaluate(xs[i], ys[i], got); });
        REQUIRE(got.size() == ref.size());
        long bad = 0;
        for (std::size_t i = 0; i < ref.size(); ++i) bad += !(got[i] == ref[i]);
        INFO("context " << kContextNames[context]);
        CHECK(bad == 0);
    }
}
#line 2154 "lit/interval.nw"
#endif
