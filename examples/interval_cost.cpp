// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 3579 "lit/interval.nw"
// examples/interval_cost: the interval benchmark with a tenth of the repetitions, for the book.
#include "support/book_values.hpp"
long work_divisor = 10;                               // 1 with --full (make bench)
// <<Compare the interval operations with Boost's fesetround policy>>
#line 3434 "lit/interval.nw"
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>
#include "verimob/linalg.hpp"
using namespace verimob;
namespace bil = boost::numeric::interval_lib;
using StdInterval = boost::numeric::interval<
    double, bil::policies<bil::save_state<bil::rounded_arith_std<double>>, bil::checking_base<double>>>;

// <<Time a kernel in nanoseconds per operation>>
#line 3451 "lit/interval.nw"
template <class Body> double ns_per_op(long ops, Body body) {     // best of five runs
    double best = HUGE_VAL;
    for (int run = 0; run < 5; ++run) {
        const auto t0 = std::chrono::steady_clock::now();
        body();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best / static_cast<double>(ops) * 1e9;
}
void report(const char* name, double ours, double theirs) {
    if (theirs > 0.0) std::printf("%-22s %10.1f %10.1f %8.1f\n", name, ours, theirs, theirs / ours);
    else std::printf("%-22s %10.1f %10s %8s\n", name, ours, "-", "-");
}
volatile double seed_a = 1.0, seed_b = 0.999;
// <<Define the interval benchmark kernels>>
#line 3468 "lit/interval.nw"
template <class I> double chain(int op, bool in_scope = false) {
    const long n = 1'000'000 / work_divisor;
    const double sa = seed_b, sb = seed_b;                 // a and b thin, near each other
    I a(sa, sa + 1e-15), b(sb, sb + 1e-15), c(0.5);
    const auto loop = [&] {
        for (long i = 0; i < n; ++i)
            c = op == 0 ? c + b - a : op == 1 ? c * b / a : c / b * a;
    };
    const double t = ns_per_op(n, [&] {
        if (in_scope) {                                  // MXCSR holds round-up already
            const UpwardScope scope;
            loop();
        } else {
            loop();
        }
    });
    if (c.lower() > 1.0) std::printf("unexpected result\n");
    return t / 2.0;
}
template <class I> I sum_products(const std::vector<I>& a, const std::vector<I>& b) {
    const std::size_t K = a.size();
    I acc(0.0);
    if constexpr (std::is_same_v<I, Interval>) {       // as the AD convolutions do it
        const UpwardScope scope;
        for (std::size_t j = 0; j < K; ++j) scope.fma(acc, a[j], b[K - 1 - j]);
    } else {
        for (std::size_t j = 0; j < K; ++j) acc += a[j] * b[K - 1 - j];
    }
    return acc;
}
template <class I> double convolution() {                    // sum a_j b_(k-j), signs mixed
    const int K = 21;
    std::vector<I> a, b;
    for (int j = 0; j < K; ++j) {
        const double sj = (j % 3 == 0 ? -1.0 : 1.0) * seed_a / (j + 1.0), w = 1e-3 / (j + 1.0);
        a.emplace_back(sj - w, sj + w);
        b.emplace_back(j % 2 == 0 ? sj - 2.0 * w : -sj - w, j % 2 == 0 ? sj + w : -sj + 2.0 * w);
    }
    const long reps = 200'000 / work_divisor;
    I sum(0.0);
    const double t = ns_per_op(reps * K, [&] {
        for (long r = 0; r < reps; ++r) sum = sum_products(a, b);
    });
    if (!(sum.lower() <= sum.upper())) std::printf("unexpected result\n");
    return t;
}
double matvec() {
    IMatrix A(10, 10);
    IVector x(10), y(10);
    for (int i = 0; i < 10; ++i) {
        x(i) = Interval(seed_b, seed_a);
        for (int j = 0; j < 10; ++j) A(i, j) = Interval(0.1 * seed_b, 0.1 * seed_a);
    }
    const long reps = 20000 / work_divisor;
    const double t = ns_per_op(reps * 200, [&] {
        for (long r = 0; r < reps; ++r) { y = A * x; x(r % 10) = y(r % 10); }
    });
    std::printf("  (matvec result y0 = %s)\n", describe(y(0)).c_str());
    return t;
}
// The interval sine as it was before Section fast-sine: MPFR at both endpoints, in both directions.
Interval sin_by_mpfr(const Interval& x) {
    const detail::IeeeScope ieee;
    if (!is_bounded(x) || !(width(x) < (2.0 * pi_interval()).lower())) return Interval(-1.0, 1.0);
    double lo = std::min(detail::directed_mpfr(mpfr_sin, x.lower(), MPFR_RNDD),
                         detail::directed_mpfr(mpfr_sin, x.upper(), MPFR_RNDD));
    double hi = std::max(detail::directed_mpfr(mpfr_sin, x.lower(), MPFR_RNDU),
                         detail::directed_mpfr(mpfr_sin, x.upper(), MPFR_RNDU));
    if (detail::may_contain_grid_point(x, 0.5, 2.0)) hi = 1.0;
    if (detail::may_contain_grid_point(x, -0.5, 2.0)) lo = -1.0;
    return Interval(std::max(lo, -1.0), std::min(hi, 1.0));
}
// The excess of the fast bounds over MPFR's tightest ones, in doubles: the largest and the mean
std::pair<long, double> sine_excess() {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    mpfr_t a, r;
    mpfr_init2(a, 53); mpfr_init2(r, 53);
    long worst = 0, total = 0, count = 0;
    for (int i = 0; i < 20000; ++i) {
        const double x = u(rng);
        mpfr_set_d(a, x, MPFR_RNDN);
        for (int q : {0, 1}) {
            const detail::SineBounds b = detail::sine_bounds(x, q);
            (q == 0 ? mpfr_sin : mpfr_cos)(r, a, MPFR_RNDD);
            const long below = detail::order_key(mpfr_get_d(r, MPFR_RNDD)) - detail::order_key(b.lo);
            (q == 0 ? mpfr_sin : mpfr_cos)(r, a, MPFR_RNDU);
            const long above = detail::order_key(b.hi) - detail::order_key(mpfr_get_d(r, MPFR_RNDU));
            worst = std::max({worst, below, above});
            total += below + above;
            count += 2;
        }
    }
    mpfr_clear(a); mpfr_clear(r);
    return {worst, static_cast<double>(total) / static_cast<double>(count)};
}
template <class Sine> double sine(Sine f, long reps) {
    Interval s(0.0);
    const long n = reps / work_divisor;
    const double t = ns_per_op(n, [&] {
        for (long i = 0; i < n; ++i) s = f(s + Interval(seed_b, seed_a));
    });
    std::printf("  (sin result %s)\n", describe(s).c_str());
    return t;
}

#line 3584 "lit/interval.nw"
int main(int argc, char** argv) {
    if (argc > 1 && std::string(argv[1]) == "--full") work_divisor = 1;
    verimob::book::BookValues v("interval_cost");
    const auto both = [&](const char* key, const char* name, double ours, double theirs) {
        report(name, ours, theirs);
        v.number(std::string(key) + "-ours", ours, ours < 10.0 ? "%.1f" : "%.0f");
        v.number(std::string(key) + "-std", theirs, theirs < 10.0 ? "%.1f" : "%.0f");
        v.number(std::string(key) + "-ratio", theirs / ours, "%.2g");
    };
    std::printf("%-22s %10s %10s %8s\n", "kernel", "ours", "fesetround", "ratio");
    both("add", "add chain", chain<Interval>(0), chain<StdInterval>(0));
    both("mul", "mul chain", chain<Interval>(1), chain<StdInterval>(1));
    both("div", "div chain", chain<Interval>(2), chain<StdInterval>(2));
    const double add_scope = chain<Interval>(0, true), mul_scope = chain<Interval>(1, true);
    report("add chain, in scope", add_scope, -1.0);
    report("mul chain, in scope", mul_scope, -1.0);
    v.number("add-scope", add_scope, add_scope < 10.0 ? "%.1f" : "%.0f");
    v.number("mul-scope", mul_scope, mul_scope < 10.0 ? "%.1f" : "%.0f");
    both("conv", "sum of 21 products", convolution<Interval>(), convolution<StdInterval>());
    const double mv = matvec();
    const double sn = sine([](const Interval& x) { return sin(x); }, 2'000'000);
    const double sm = sine(sin_by_mpfr, 200'000);
    report("10x10 matvec (Eigen)", mv, -1.0);
    report("sin (fast; MPFR)", sn, sm);
    v.number("matvec", mv, "%.0f");
    v.number("sin", sn, "%.0f");                          // in nanoseconds
    v.number("sin-mpfr", sm / 1000.0, "%.1f");            // in microseconds
    v.number("sin-ratio", sm / sn, "%.0f");
    const auto [worst, mean] = sine_excess();
    std::printf("sin, cos bounds beyond MPFR's: at most %ld doubles, %.2f on average\n", worst, mean);
    v.number("sin-ulps", static_cast<double>(worst), "%.0f");
    v.number("sin-ulps-mean", mean, "%.1f");
}
