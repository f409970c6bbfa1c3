// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 3087 "lit/interval.nw"
#include <climits>
#include <cstdlib>
#include <fstream>
#include <string>
#include "verimob/interval.hpp"
#include "../support/prelude.hpp"
#include "../support/flushing.hpp"

namespace {
// <<Evaluate with the caller's flush-to-zero and denormals-are-zero bits set>>
#line 3107 "lit/interval.nw"
template <class Fn> auto flushing(Fn fn) {
    verimob::test::Flushing flush;
    auto result = flush.run(fn);
    CHECK(flush.lost() == 0);                              // the library left the bits set
    return result;
}
#line 3097 "lit/interval.nw"
bool encloses(const Interval& x, const Big& v) { return verimob::test::inside(v, x.lower(), x.upper()); }
}  // namespace

// <<Attack the interval layer with a flushing caller>>
#line 3167 "lit/interval.nw"
TEST_CASE("a caller with flush-to-zero and denormals-are-zero loses no enclosure", "[interval][attacks]") {
    const double tiny = 1e-320, tinier = 1e-321;
    const Interval s = flushing([&] { return sin(Interval(tiny)); });
    CHECK(encloses(s, sin(Big(tiny))));
    CHECK(s.upper() > 0.0);
    const Interval e = flushing([] { return exp(Interval(-740.0)); });
    CHECK(encloses(e, exp(Big(-740.0))));
    const Interval parsed = flushing([] { return Interval("1e-310"); });
    CHECK(encloses(parsed, Big("1e-310")));
    const Interval a = flushing([] { return abs(Interval(-5e-324, 1.0)); });
    CHECK(a.lower() >= 0.0);
    CHECK(encloses(a, Big(5e-324)));
    CHECK_FALSE(flushing([&] { return contains(Interval(tiny, 1.0), 0.0); }));
    CHECK_FALSE(flushing([&] { return subset(Interval(0.0, tiny), Interval(0.0)); }));
    CHECK(flushing([&] { return certainly_positive(Interval(tiny, 1.0)); }));
    CHECK_THROWS_WITH(flushing([&] { return Interval(tiny, tinier); }), Contains("inverted"));
    CHECK_THROWS_WITH(flushing([&] { return sqrt(Interval(-tiny, 1.0)); }), Contains("sqrt"));
    CHECK(flushing([&] { return mid(Interval(tiny)); }) == tiny);
    CHECK(flushing([&] { return mag(Interval(0.0, tiny)); }) == tiny);
    const double twice = 2.0 * tiny;                               // computed here, without flushing
    CHECK(flushing([&] { return hull(Interval(tiny), Interval(twice)); }) == Interval(tiny, twice));
    const std::string printed = flushing([&] { return to_string(Interval(tiny)); });
    CHECK(subset(Interval(tiny), Interval(printed)));
    const Interval l = flushing([] { return log(Interval(5e-324)); });
    CHECK(encloses(l, log(Big(5e-324))));
    const Interval num(0x0.0000000000069p-1022, 0x0.000000000006dp-1022), den(0x0.0000000000003p-1022, 5.64e102);
    const Interval q = flushing([&] { return num / den; });          // Boost tests zero_in(den) first
    CHECK(encloses(q, Big(num.lower()) / Big(den.lower())));
    CHECK(encloses(q, Big(num.upper()) / Big(den.upper())));
}
// <<Attack the integer power>>
#line 3205 "lit/interval.nw"
TEST_CASE("integer powers: x^0 = 1 everywhere, x^INT_MIN is enclosed", "[interval][attacks]") {
    CHECK(pow(Interval(0.0), 0) == Interval(1.0));
    CHECK(pow(Interval(-2.0, 3.0), 0) == Interval(1.0));
    const Interval x(1.0, 1.0000001);
    const Interval p = pow(x, INT_MIN);
    CHECK(encloses(p, verimob::test::pow(Big(1.0), INT_MIN)));
    CHECK(encloses(p, verimob::test::pow(Big(x.upper()), INT_MIN)));
    CHECK(p.upper() <= 1.0);
    CHECK(pow(Interval(-1.0), INT_MIN) == Interval(1.0));
    CHECK(encloses(pow(x, INT_MAX), verimob::test::pow(Big(x.upper()), INT_MAX)));
    CHECK_THROWS_AS(pow(Interval(0.5, 2.0), INT_MIN), IntervalError);    // 2^(2^31) overflows
    CHECK(encloses(pow(Interval(1e300), -2), verimob::test::pow(Big(1e300), -2)));   // x^2 overflows, x^-2 not
    CHECK(encloses(pow(Interval(2.0), INT_MIN), verimob::test::pow(Big(2.0), INT_MIN)));
    CHECK(encloses(pow(Interval(-7.4), -662), verimob::test::pow(Big(-7.4), -662)));
    const Interval odd = pow(Interval(-2.0, -0.5), -3);                          // negative, decreasing
    CHECK(encloses(odd, Big(-8.0)));
    CHECK(encloses(odd, Big(-0.125)));
    CHECK(odd.upper() < 0.0);
}

TEST_CASE("a real power with an unbounded exponent is a half-line, not an overflow", "[interval][attacks]") {
    const Interval y(0x1.ffffffffffff9p-1, HUGE_VAL);
    Interval p;
    REQUIRE_NOTHROW(p = pow(Interval(1.0078125), y));
    CHECK(p.upper() == HUGE_VAL);
    CHECK(encloses(p, verimob::test::pow(Big(1.0078125), Big(y.lower()))));
    CHECK_THROWS_AS(pow(Interval(2.0), Interval(2000.0)), IntervalError);       // bounded operands overflow
}

TEST_CASE("the order of bracketed decimals is decided before rounding", "[interval][attacks]") {
    CHECK_THROWS_WITH(Interval("[2.91e-327, -0e150]"), Contains("inverted"));     // both round to zero
    CHECK_THROWS_WITH(Interval("[1e-400, 0]"), Contains("inverted"));
    CHECK_NOTHROW(Interval("[0.1, 0.1]"));                                        // equal decimals
    CHECK_NOTHROW(Interval("[-0, 0]"));
}
// <<Attack the measures and the trigonometric functions with huge intervals>>
#line 3251 "lit/interval.nw"
TEST_CASE("huge intervals: widths round up to infinity, sin and cos give [-1, 1]", "[interval][attacks]") {
    const double top = std::numeric_limits<double>::max();
    const Interval huge(-1e308, 1e308), widest(-top, top);
    CHECK(width(huge) == HUGE_VAL);
    CHECK(width(Interval(0.0, HUGE_VAL)) == HUGE_VAL);
    CHECK(width(Interval(-1e308, 0.5e308)) >= 1.5e308);
    CHECK(rad(huge) >= 1e308);
    CHECK(sin(widest) == Interval(-1.0, 1.0));
    CHECK(cos(widest) == Interval(-1.0, 1.0));
    CHECK(sin(huge) == Interval(-1.0, 1.0));
    CHECK(cos(Interval(0.0, 1e300)) == Interval(-1.0, 1.0));
    for (double x : {top, -top}) {                    // x - pi/2 would overflow in the double grid test
        CHECK(encloses(cos(Interval(x)), cos(Big(x))));
        CHECK(encloses(sin(Interval(x)), sin(Big(x))));
    }
}

TEST_CASE("trigonometric functions of large point arguments are tight", "[interval][attacks]") {
    for (double x : {1e6, 123456789.0, 0x1p52, 0x1p60, 1e22, 1e300}) {
        INFO("x = " << x);
        const Interval s = sin(Interval(x)), c = cos(Interval(x));
        CHECK(encloses(s, sin(Big(x))));
        CHECK(encloses(c, cos(Big(x))));
        CHECK(width(s) < 1e-15);
        CHECK(width(c) < 1e-15);
        Interval t;
        REQUIRE_NOTHROW(t = tan(Interval(x)));
        CHECK(encloses(t, tan(Big(x))));
    }
}
// <<Attack the build flags>>
#line 3289 "lit/interval.nw"
namespace {
std::string compile_with(const std::string& flags) {
    const std::string dir = "build/attacks";
    (void)std::system(("mkdir -p " + dir).c_str());
    std::ofstream(dir + "/probe.cpp") << "#include \"verimob/interval.hpp\"\nint main() { return 0; }\n";
    const char* cxx = std::getenv("CXX");
    const std::string cmd = std::string(cxx && *cxx ? cxx : "g++") + " -std=c++20 -fsyntax-only " + flags +
                            " -Itangled/include -isystem /usr/include/eigen3 " + dir + "/probe.cpp > " + dir +
                            "/probe.log 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(dir + "/probe.log");
    std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return (status == 0 ? "compiled\n" : "refused\n") + log;
}
}  // namespace

TEST_CASE("the library refuses to compile without its rounding flags", "[interval][attacks][build]") {
    CHECK_THAT(compile_with("-frounding-math"), Catch::Matchers::StartsWith("compiled"));
    for (const char* bad : {"-frounding-math -ffast-math", "-frounding-math -ffinite-math-only",
                            "-frounding-math -fassociative-math -fno-signed-zeros -fno-trapping-math",
                            "-frounding-math -freciprocal-math", ""}) {
        INFO("flags: " << bad);
        const std::string out = compile_with(bad);
        CHECK_THAT(out, Catch::Matchers::StartsWith("refused"));
        CHECK_THAT(out, Contains("Verimob"));
    }
}
// <<Attack the build flags>>
#line 3333 "lit/interval.nw"
namespace {
const char* const kFlaglessProbe = R"(#include <cfenv>
#include <cstdio>
#include <random>
#include "verimob/interval.hpp"
using namespace verimob;
long mismatches(const double* lib, const double* ref, int n) {
    long bad = 0;
    for (int k = 0; k < n; ++k) bad += std::bit_cast<long>(lib[k]) != std::bit_cast<long>(ref[k]);
    return bad;
}
int main() {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    long bad = 0;
    for (int i = 0; i < 20000; ++i) {
        double v[6];
        for (double& x : v) x = u(rng);
        for (int k = 0; k < 6; k += 2) if (v[k + 1] < v[k]) std::swap(v[k], v[k + 1]);
        const double square = v[1] * v[1];
        double lib[12], ref[12];
        {
            detail::MxcsrRounding r;
            lib[0] = r.add_down(v[0], v[2]); lib[1] = r.add_up(v[0], v[2]);
            lib[2] = r.sub_down(v[0], v[2]); lib[3] = r.sub_up(v[0], v[2]);
            lib[4] = r.mul_down(v[0], v[2]); lib[5] = r.mul_up(v[0], v[2]);
            lib[6] = r.div_down(v[0], v[2]); lib[7] = r.div_up(v[0], v[2]);
            lib[8] = r.sqrt_down(square); lib[9] = r.sqrt_up(square);
        }
        Interval acc(v[4], v[5]);
        { const UpwardScope scope; scope.fma(acc, Interval(v[0], v[1]), Interval(v[2], v[3])); }
        lib[10] = acc.lower(); lib[11] = acc.upper();
        volatile double a = v[0], b = v[1], c = v[2], d = v[3], a0 = v[4], b0 = v[5], s = square, t;
        for (int dir : {0, 1}) {
            std::fesetround(dir == 0 ? FE_DOWNWARD : FE_UPWARD);
            t = a + c; ref[0 + dir] = t; t = a - c; ref[2 + dir] = t; t = a * c; ref[4 + dir] = t;
            t = a / c; ref[6 + dir] = t; t = std::sqrt(s); ref[8 + dir] = t;
            if (dir == 0) t = a0 + std::min(std::min(a * c, a * d), std::min(b * c, b * d));
            else t = b0 + std::max(std::max(a * c, a * d), std::max(b * c, b * d));
            ref[10 + dir] = t;
        }
        std::fesetround(FE_TONEAREST);
        bad += mismatches(lib, ref, 12);
    }
    const Interval third = Interval(1.0) / Interval(3.0), two_thirds = Interval(2.0) / Interval(3.0);
    const Interval sum = Interval(0.1) + Interval(0.2), prod = Interval(0.1) * Interval(3.0);
    bad += !(third.lower() < third.upper()) + !(two_thirds.lower() < two_thirds.upper());
    bad += !(sum.lower() < sum.upper()) + !(prod.lower() < prod.upper());
    std::printf("%ld mismatches\n", bad);
    return bad != 0;
}
)";
}  // namespace

TEST_CASE("the rounding object is exact in a build without -frounding-math", "[interval][attacks][build]") {
#if defined(__x86_64__) && defined(__SSE2_MATH__)
    const std::string dir = "build/attacks";
    (void)std::system(("mkdir -p " + dir).c_str());
    std::ofstream(dir + "/flagless.cpp") << kFlaglessProbe;
    const char* cxx = std::getenv("CXX");
    const std::string cmd = std::string(cxx && *cxx ? cxx : "g++") +
                            " -std=c++20 -O2 -D__ROUNDING_MATH__ -Itangled/include -isystem /usr/include/eigen3 " +
                            dir + "/flagless.cpp -o " + dir + "/flagless -lmpfr -lgmp > " + dir +
                            "/flagless.log 2>&1 && " + dir + "/flagless >> " + dir + "/flagless.log 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(dir + "/flagless.log");
    const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    INFO(log);
    CHECK(status == 0);
    CHECK_THAT(log, Contains("0 mismatches"));
#endif
}
