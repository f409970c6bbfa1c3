// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 2421 "lit/interval.nw"
#include <functional>
#include <random>
#include "verimob/interval.hpp"
#include "../support/prelude.hpp"

namespace {
// <<Draw random intervals over a domain>>
#line 2437 "lit/interval.nw"
struct Domain { double lo, hi; bool log_scale = false; };

Interval random_interval(std::mt19937_64& rng, Domain d) {
    std::uniform_real_distribution<double> centre(d.lo, d.hi), expo(-15.0, 1.0);
    std::uniform_real_distribution<double> decade(std::log10(std::max(d.lo, 1e-300)), std::log10(std::max(d.hi, 1e-300)));
    for (;;) {
        const double c = d.log_scale ? std::pow(10.0, decade(rng)) : centre(rng);
        const double w = std::pow(10.0, expo(rng)) * std::max(1.0, std::fabs(c));
        const double lo = c - 0.5 * w, hi = c + 0.5 * w;
        if (lo >= d.lo && hi <= d.hi && lo <= hi) return Interval(lo, hi);
    }
}

std::vector<double> sample_points(std::mt19937_64& rng, const Interval& x) {
    std::vector<double> pts{x.lower(), x.upper(), mid(x)};
    std::uniform_real_distribution<double> u(x.lower(), x.upper());
    for (int i = 0; i < 8; ++i) pts.push_back(u(rng));
    // multiples of pi/2 inside x (extrema of sin and cos, poles of tan)
    const Big half_pi = verimob::test::big_pi() / Big(2.0);
    const double k0 = mag(x) > 1e6 ? 0.0 : std::ceil(x.lower() / (M_PI / 2)), k1 = std::floor(x.upper() / (M_PI / 2));
    if (mag(x) > 1e6) return pts;                  // grid points only where k is exact
    for (double k = k0 - 1; k <= k1 + 1 && k - k0 < 16; ++k) {
        const double p = (Big(k) * half_pi).to_double();
        if (contains(x, p)) pts.push_back(p);
    }
    return pts;
}
// <<Check containment of a unary function at sample points>>
#line 2467 "lit/interval.nw"
using IntervalFn = std::function<Interval(const Interval&)>;
using BigFn = std::function<Big(const Big&)>;

// Returns the number of (interval, point) pairs checked; fails the test on the first miss.
int check_unary(const char* name, IntervalFn f, BigFn ref, Domain d, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    int checked = 0;
    for (int i = 0; i < 2000; ++i) {
        const Interval x = random_interval(rng, d);
        const Interval y = f(x);
        for (double p : sample_points(rng, x)) {
            const Big v = ref(Big(p));
            if (!verimob::test::inside(v, y.lower(), y.upper())) {
                FAIL_CHECK(name << "(" << x << ") = " << y << " misses " << name << "(" << p
                                << ") = " << v.str());
                return checked;
            }
            ++checked;
        }
    }
    return checked;
}
#line 2429 "lit/interval.nw"
}  // namespace

// <<Test containment of every unary function>>
#line 2496 "lit/interval.nw"
TEST_CASE("elementary functions enclose their 200-bit values", "[interval][elementary]") {
    struct Case { const char* name; IntervalFn f; BigFn ref; Domain d; };
    const std::vector<Case> cases = {
        {"sqrt", [](auto& x) { return sqrt(x); }, [](auto& x) { return sqrt(x); }, {0.0, 1e6}},
        {"exp", [](auto& x) { return exp(x); }, [](auto& x) { return exp(x); }, {-700.0, 700.0}},
        {"log", [](auto& x) { return log(x); }, [](auto& x) { return log(x); }, {1e-300, 1e300, true}},
        {"log1", [](auto& x) { return log(x); }, [](auto& x) { return log(x); }, {1e-3, 10.0}},
        {"sin", [](auto& x) { return sin(x); }, [](auto& x) { return sin(x); }, {-100.0, 100.0}},
        {"cos", [](auto& x) { return cos(x); }, [](auto& x) { return cos(x); }, {-100.0, 100.0}},
        {"atan", [](auto& x) { return atan(x); }, [](auto& x) { return atan(x); }, {-1e8, 1e8}},
        {"atan1", [](auto& x) { return atan(x); }, [](auto& x) { return atan(x); }, {-10.0, 10.0}},
        {"sqrt1", [](auto& x) { return sqrt(x); }, [](auto& x) { return sqrt(x); }, {1e-300, 1e300, true}},
        {"asin", [](auto& x) { return asin(x); }, [](auto& x) { return asin(x); }, {-1.0, 1.0}},
        {"acos", [](auto& x) { return acos(x); }, [](auto& x) { return acos(x); }, {-1.0, 1.0}},
        {"sqr", [](auto& x) { return sqr(x); }, [](auto& x) { return verimob::test::sqr(x); }, {-1e10, 1e10}},
        {"abs", [](auto& x) { return abs(x); }, [](auto& x) { return verimob::test::abs(x); }, {-1e10, 1e10}},
        {"pow3", [](auto& x) { return pow(x, 3); }, [](auto& x) { return verimob::test::pow(x, 3); }, {-1e5, 1e5}},
        {"pow4", [](auto& x) { return pow(x, 4); }, [](auto& x) { return verimob::test::pow(x, 4); }, {-1e5, 1e5}},
        {"pow-3", [](auto& x) { return pow(x, -3); }, [](auto& x) { return verimob::test::pow(x, -3); }, {0.01, 1e5}},
        {"pow2.5", [](auto& x) { return pow(x, 2.5); },
                   [](auto& x) { return verimob::test::pow(x, Big(2.5)); }, {1e-5, 1e5}},
        {"pow^pi", [](auto& x) { return pow(x, Interval(M_PI)); },
                   [](auto& x) { return verimob::test::pow(x, Big(M_PI)); }, {1e-5, 1e5}},
    };
    std::uint64_t seed = 1;
    for (const auto& c : cases) {
        INFO("function " << c.name);
        CHECK(check_unary(c.name, c.f, c.ref, c.d, seed++) > 20000);
    }
}

TEST_CASE("tan encloses its values away from the poles and refuses a pole", "[interval][elementary]") {
    const Big pi = verimob::test::big_pi();
    for (int k = -3; k <= 3; ++k) {
        const double shift = (Big(double(k)) * pi).to_double();
        const Domain d{shift - 1.5, shift + 1.5};   // 1.5 < pi/2: no pole inside
        CHECK(check_unary("tan", [](auto& x) { return tan(x); }, [](auto& x) { return tan(x); }, d,
                          100 + k) > 20000);
    }
    CHECK_THROWS_AS(tan(Interval(1.5, 1.6)), IntervalError);             // pi/2 = 1.5707...
    CHECK_THROWS_AS(tan(Interval(-5.0, -4.0)), IntervalError);           // -3 pi/2 = -4.712...
    const double below = std::nextafter(M_PI / 2, 0.0);                  // M_PI/2 < pi/2
    CHECK_NOTHROW(tan(Interval(1.0, below)));
}
// <<Test containment of the binary operations>>
#line 2547 "lit/interval.nw"
TEST_CASE("the four operations and pow enclose their 200-bit values", "[interval][arithmetic]") {
    using BinI = std::function<Interval(const Interval&, const Interval&)>;
    using BinB = std::function<Big(const Big&, const Big&)>;
    struct Case { const char* name; BinI f; BinB ref; Domain dx, dy; };
    const std::vector<Case> cases = {
        {"+", [](auto& x, auto& y) { return x + y; }, [](auto& x, auto& y) { return x + y; }, {-1e6, 1e6}, {-1e6, 1e6}},
        {"-", [](auto& x, auto& y) { return x - y; }, [](auto& x, auto& y) { return x - y; }, {-1e6, 1e6}, {-1e-3, 1e-3}},
        {"*", [](auto& x, auto& y) { return x * y; }, [](auto& x, auto& y) { return x * y; }, {-1e6, 1e6}, {-10.0, 10.0}},
        {"/", [](auto& x, auto& y) { return x / y; }, [](auto& x, auto& y) { return x / y; }, {-1e6, 1e6}, {0.001, 1e3}},
        {"/-", [](auto& x, auto& y) { return x / y; }, [](auto& x, auto& y) { return x / y; }, {-1.0, 1.0}, {-1e3, -1e-3}},
        {"pow", [](auto& x, auto& y) { return pow(x, y); },
                [](auto& x, auto& y) { return verimob::test::pow(x, y); }, {1e-3, 1e3}, {-20.0, 20.0}},
    };
    std::mt19937_64 rng(42);
    for (const auto& c : cases) {
        INFO("operation " << c.name);
        int checked = 0, missed = 0;
        for (int i = 0; i < 2000; ++i) {
            const Interval x = random_interval(rng, c.dx), y = random_interval(rng, c.dy);
            const Interval z = c.f(x, y);
            const auto px = sample_points(rng, x), py = sample_points(rng, y);
            for (std::size_t j = 0; j < std::min(px.size(), py.size()); ++j) {
                const Big v = c.ref(Big(px[j]), Big(py[j]));
                if (!verimob::test::inside(v, z.lower(), z.upper())) ++missed;
                ++checked;
            }
        }
        CHECK(missed == 0);
        CHECK(checked > 20000);
    }
}
// <<Test tightness of the monotone functions>>
#line 2587 "lit/interval.nw"
TEST_CASE("monotone functions are tight to one ulp", "[interval][elementary]") {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 2000; ++i) {
        const Interval x = random_interval(rng, {-50.0, 50.0});
        const Interval y = exp(x);
        const double lo_ref = exp(Big(x.lower())).to_double(), hi_ref = exp(Big(x.upper())).to_double();
        CHECK(y.lower() >= std::nextafter(lo_ref, -HUGE_VAL));
        CHECK(y.upper() <= std::nextafter(hi_ref, HUGE_VAL));
    }
    const Interval s = sin(Interval(0.5, 3.0));          // contains pi/2
    CHECK(s.upper() == 1.0);
    CHECK(s.lower() <= std::sin(0.5));
    CHECK(s.lower() > 0.14);                              // sin(3) = 0.1411..
    const Interval c = cos(Interval(3.0, 3.5));           // contains pi
    CHECK(c.lower() == -1.0);
    CHECK(c.upper() < -0.93);                             // cos(3.5) = -0.936..
    CHECK(sin(Interval(0.0, 7.0)) == Interval(-1.0, 1.0));
    const Interval small = sin(Interval(0.1, 0.2));
    CHECK(width(small) < 0.1);
}
