// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 25 "lit/interval.nw"
// verimob/interval.hpp — verified interval arithmetic over double.
#pragma once
#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <boost/numeric/interval.hpp>
#include <mpfr.h>

#include "verimob/scalar.hpp"

namespace verimob {

namespace detail {
// <<Bound the endpoint products in round-up mode>>
#line 436 "lit/interval.nw"
#if defined(__x86_64__) && defined(__SSE2_MATH__)
// [a0 + min{ac, ad, bc, bd}, b0 + max{...}] in round-up mode; the lower bound as
// -((-a0) + max{(-a)c, (-a)d, (-b)c, (-b)d})
inline std::pair<double, double> upward_endpoint_products(double a, double b, double c, double d,
                                                          double a0, double b0) noexcept {
    double na = -a, nb = -b, na0 = -a0;                       // exact negations, hidden below
    asm volatile("" : "+x"(a), "+x"(b), "+x"(c), "+x"(d), "+x"(na), "+x"(nb), "+x"(na0), "+x"(b0));
    double hi = b0 + std::max(std::max(a * c, a * d), std::max(b * c, b * d));
    double nlo = na0 + std::max(std::max(na * c, na * d), std::max(nb * c, nb * d));
    asm volatile("" : "+x"(hi), "+x"(nlo));
    return {-nlo, hi};
}
#endif
// <<Define the MXCSR rounding object>>
#line 272 "lit/interval.nw"
#if defined(__x86_64__) && defined(__SSE2_MATH__)
struct MxcsrRounding {
    using unprotected_rounding = MxcsrRounding;
    MxcsrRounding() noexcept {
        asm volatile("stmxcsr %0" : "=m"(saved_));
        word_ = saved_;
        if (saved_ & kFlush) [[unlikely]] load(saved_ & ~kFlush);   // Boost's sign tests must see subnormals
    }
    ~MxcsrRounding() {
        if (word_ != saved_) asm volatile("ldmxcsr %0" : : "m"(saved_));
    }
    MxcsrRounding(const MxcsrRounding&) = delete;
    MxcsrRounding& operator=(const MxcsrRounding&) = delete;
    void init() noexcept {}
    
// <<Switch the MXCSR mode and make the operands opaque>>
#line 312 "lit/interval.nw"
static constexpr unsigned kNearest = 0x0000u, kUp = 0x4000u;
static constexpr unsigned kFlush = 0x8000u | 0x0040u;            // FTZ, DAZ
static constexpr unsigned kClear = 0x6000u | kFlush;               // and RC
void load(unsigned w) noexcept {
    word_ = w;
    asm volatile("ldmxcsr %0" : : "m"(word_));
}
void ensure(unsigned rc) noexcept {                  // no write if MXCSR holds the word already
    const unsigned w = (saved_ & ~kClear) | rc;
    if (word_ != w) load(w);
}
void mode(unsigned rc, double& a, double& b) noexcept {
    ensure(rc);
    asm volatile("" : "+x"(a), "+x"(b));
}
void mode(unsigned rc, double& a) noexcept {
    ensure(rc);
    asm volatile("" : "+x"(a));
}
static double done(double r) noexcept {
    asm volatile("" : "+x"(r));
    return r;
}
#line 287 "lit/interval.nw"
    
// <<Define the directed operations of the MXCSR rounding object>>
#line 346 "lit/interval.nw"
double add_up(double x, double y) noexcept { mode(kUp, x, y); return done(x + y); }
double sub_up(double x, double y) noexcept { mode(kUp, x, y); return done(x - y); }
double mul_up(double x, double y) noexcept { mode(kUp, x, y); return done(x * y); }
double div_up(double x, double y) noexcept { mode(kUp, x, y); return done(x / y); }
// lower bounds by negation: down(x op y) = -up((-x) op' y), op' = op with + and - exchanged
double add_down(double x, double y) noexcept { double n = -x; mode(kUp, n, y); return -done(n - y); }
double sub_down(double x, double y) noexcept { double n = -x; mode(kUp, n, y); return -done(n + y); }
double mul_down(double x, double y) noexcept { double n = -x; mode(kUp, n, y); return -done(n * y); }
double div_down(double x, double y) noexcept { double n = -x; mode(kUp, n, y); return -done(n / y); }
double median(double x, double y) noexcept { mode(kNearest, x, y); return done((x + y) / 2); }
double sqrt_up(double x) noexcept { mode(kUp, x); return done(std::sqrt(x)); }
// <<Round a square root down in round-up mode>>
#line 400 "lit/interval.nw"
double sqrt_down(double x) noexcept {
    mode(kUp, x);
    const double s = done(std::sqrt(x)), p = done(s * s);
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(s);
    if (bits - 1 >= 0x7fefffffffffffffu) return s;             // s = +-0, negative, inf or NaN
    if (std::bit_cast<std::uint64_t>(p) == std::bit_cast<std::uint64_t>(x)) return s;   // s s = x
    return std::bit_cast<double>(bits - 1);                      // the double below s
}
#line 358 "lit/interval.nw"
double int_down(double x) noexcept { return std::floor(x); }
double int_up(double x) noexcept { return std::ceil(x); }
std::pair<double, double> endpoint_products(double a, double b, double c, double d, double a0,
                                            double b0) noexcept {
    ensure(kUp);
    return upward_endpoint_products(a, b, c, d, a0, b0);
}
template <class U> double conv_down(const U& v) noexcept { return exact_double(v); }
template <class U> double conv_up(const U& v) noexcept { return exact_double(v); }
template <class U> static double exact_double(const U& v) noexcept {
    static_assert(std::is_same_v<U, double> || std::is_same_v<U, float> ||
                      (std::is_integral_v<U> && sizeof(U) <= 4),
                  "MxcsrRounding converts only types whose values are doubles");
    return static_cast<double>(v);
}
#line 288 "lit/interval.nw"
private:
    unsigned saved_, word_;                                  // the caller's MXCSR; MXCSR now
};
using Rounding = MxcsrRounding;
#else
using Rounding = boost::numeric::interval_lib::save_state<
    boost::numeric::interval_lib::rounded_arith_std<double>>;
#endif
#line 458 "lit/interval.nw"
using BoostInterval = boost::numeric::interval<
    double, boost::numeric::interval_lib::policies<
                Rounding, boost::numeric::interval_lib::checking_base<double>>>;
// <<Multiply and add with the endpoint kernel>>
#line 467 "lit/interval.nw"
inline BoostInterval endpoint_product(const BoostInterval& x, const BoostInterval& y,
                                      const BoostInterval& acc = BoostInterval(0.0)) noexcept {
#if defined(__x86_64__) && defined(__SSE2_MATH__)
    MxcsrRounding rnd;
    const auto [lo, hi] = rnd.endpoint_products(x.lower(), x.upper(), y.lower(), y.upper(),
                                                acc.lower(), acc.upper());
    return BoostInterval(lo, hi, true);
#else
    return acc + x * y;
#endif
}
// <<Clear flush-to-zero and denormals-are-zero for a scope>>
#line 520 "lit/interval.nw"
#if defined(__x86_64__) && defined(__SSE2_MATH__)
class IeeeScope {
public:
    IeeeScope() noexcept {
        asm volatile("stmxcsr %0" : "=m"(saved_));
        if (saved_ & kFlushBits) [[unlikely]] {
            const unsigned w = saved_ & ~kFlushBits;
            asm volatile("ldmxcsr %0" : : "m"(w) : "memory");
            changed_ = true;
        }
    }
    ~IeeeScope() {
        if (changed_) [[unlikely]] { asm volatile("ldmxcsr %0" : : "m"(saved_) : "memory"); }
    }
    IeeeScope(const IeeeScope&) = delete;
    IeeeScope& operator=(const IeeeScope&) = delete;
    static bool caller_flushes() noexcept {
        unsigned w;
        asm volatile("stmxcsr %0" : "=m"(w));
        return (w & kFlushBits) != 0;
    }
private:
    static constexpr unsigned kFlushBits = 0x8000u | 0x0040u;      // FTZ, DAZ
    unsigned saved_ = 0;
    bool changed_ = false;
};
#else
struct IeeeScope {                 // other machines: no flush bits to clear
    static bool caller_flushes() noexcept { return false; }
};
#endif
// <<Compare doubles without reading them as floating point>>
#line 574 "lit/interval.nw"
inline std::int64_t order_key(double x) noexcept {
    const std::int64_t i = std::bit_cast<std::int64_t>(x);
    return i >= 0 ? i : -(i & std::numeric_limits<std::int64_t>::max());
}
inline bool le(double a, double b) noexcept { return order_key(a) <= order_key(b); }
inline bool lt(double a, double b) noexcept { return order_key(a) < order_key(b); }
inline bool same(double a, double b) noexcept { return order_key(a) == order_key(b); }
inline bool is_zero(double a) noexcept { return order_key(a) == 0; }
inline double min_of(double a, double b) noexcept { return lt(b, a) ? b : a; }
inline double max_of(double a, double b) noexcept { return lt(a, b) ? b : a; }
inline double magnitude(double a) noexcept {             // |a|, by clearing the sign bit
    return std::bit_cast<double>(std::bit_cast<std::uint64_t>(a) & ~(std::uint64_t(1) << 63));
}
// <<Evaluate an MPFR function at a double in directed rounding>>
#line 629 "lit/interval.nw"
using MpfrFunction = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

struct MpfrScratch {                 // two 53-bit registers per thread
    mpfr_t arg, res;
    MpfrScratch() { mpfr_init2(arg, 53); mpfr_init2(res, 53); }
    ~MpfrScratch() { mpfr_clear(arg); mpfr_clear(res); }
    MpfrScratch(const MpfrScratch&) = delete;
    MpfrScratch& operator=(const MpfrScratch&) = delete;
};

inline MpfrScratch& mpfr_scratch() {
    thread_local MpfrScratch scratch;
    return scratch;
}

// f(x) rounded down (MPFR_RNDD) or up (MPFR_RNDU) to a double.
inline double directed_mpfr(MpfrFunction f, double x, mpfr_rnd_t rnd) {
    const IeeeScope ieee;
    MpfrScratch& s = mpfr_scratch();
    mpfr_set_d(s.arg, x, MPFR_RNDN);   // exact: every double has <= 53 bits
    f(s.res, s.arg, rnd);
    return mpfr_get_d(s.res, rnd);
}
#line 55 "lit/interval.nw"
}  // namespace detail
using detail::BoostInterval;

// <<Declare the interval error>>
#line 669 "lit/interval.nw"
class IntervalError : public std::domain_error {
public:
    using std::domain_error::domain_error;
};

#line 60 "lit/interval.nw"
class Interval {
// <<Construct an interval and read its bounds>>
#line 684 "lit/interval.nw"
public:
    Interval() noexcept : b_(0.0, 0.0) {}
    Interval(double x) : b_(x, x) {                       // NOLINT: exact
        if (std::isnan(x) || std::isinf(x))
            throw IntervalError("verimob::Interval: a point interval needs a finite double, got " +
                                std::to_string(x));
    }
    Interval(double lo, double hi) : b_(lo, hi, true) { check_bounds(lo, hi); }
    explicit Interval(std::string_view decimal);          // encloses the real number written
    static Interval entire() noexcept {
        return Interval(BoostInterval(-HUGE_VAL, HUGE_VAL, true), Unchecked{});
    }
    double lower() const noexcept { return b_.lower(); }
    double upper() const noexcept { return b_.upper(); }
    const BoostInterval& boost() const noexcept { return b_; }
// <<Check the bounds of a new interval>>
#line 709 "lit/interval.nw"
private:
    struct Unchecked {};
    Interval(const BoostInterval& b, Unchecked) noexcept : b_(b) {}
    static void check_bounds(double lo, double hi) {
        if (std::isnan(lo) || std::isnan(hi))
            throw IntervalError("verimob::Interval: NaN bound in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
        if (!detail::le(lo, hi))
            throw IntervalError("verimob::Interval: inverted bounds, lower " + describe_bound(lo) +
                                " > upper " + describe_bound(hi));
        if (lo == HUGE_VAL || hi == -HUGE_VAL)
            throw IntervalError("verimob::Interval: [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "] contains no real number");
    }
    static std::string describe_bound(double v) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return buf;
    }
    BoostInterval b_;
// <<Declare the compound assignments of an interval>>
#line 742 "lit/interval.nw"
public:
    // For results that are valid by construction (Boost's negation, sqrt, abs).
    static Interval unchecked(const BoostInterval& b) noexcept { return Interval(b, Unchecked{}); }
    Interval& operator+=(const Interval& y);
    Interval& operator-=(const Interval& y);
    Interval& operator*=(const Interval& y);
    Interval& operator/=(const Interval& y);
#line 64 "lit/interval.nw"
};

// <<Check the result of an interval operation>>
#line 752 "lit/interval.nw"
inline std::string describe(const Interval& x);   // "[lo, hi]", rounded outward

inline bool is_bounded(const Interval& x) noexcept {
    return std::isfinite(x.lower()) && std::isfinite(x.upper());
}

[[gnu::cold, gnu::noinline]] inline Interval checked_result_slow(const BoostInterval& r, const char* op,
                                                              const Interval& x, const Interval& y) {
    if (std::isnan(r.lower()) || std::isnan(r.upper()))
        throw IntervalError(std::string("verimob::Interval: NaN in ") + describe(x) + " " + op +
                            " " + describe(y));
    if (is_bounded(x) && is_bounded(y))
        throw IntervalError(std::string("verimob::Interval: overflow in ") + describe(x) + " " +
                            op + " " + describe(y));
    return Interval::unchecked(r);
}
inline Interval checked_result(const BoostInterval& r, const char* op, const Interval& x,
                               const Interval& y) {
    if (std::isfinite(r.lower()) && std::isfinite(r.upper())) [[likely]]
        return Interval::unchecked(r);
    return checked_result_slow(r, op, x, y);
}
// <<Define the four interval operations>>
#line 783 "lit/interval.nw"
inline Interval operator+(const Interval& x, const Interval& y) {
    return checked_result(x.boost() + y.boost(), "+", x, y);
}
inline Interval operator-(const Interval& x, const Interval& y) {
    return checked_result(x.boost() - y.boost(), "-", x, y);
}
inline Interval operator*(const Interval& x, const Interval& y) {
    if (is_bounded(x) && is_bounded(y)) [[likely]]
        return checked_result(detail::endpoint_product(x.boost(), y.boost()), "*", x, y);
    return checked_result(x.boost() * y.boost(), "*", x, y);
}
inline Interval operator/(const Interval& x, const Interval& y) {
    if (detail::le(y.lower(), 0.0) && detail::le(0.0, y.upper()))
        throw IntervalError("verimob::Interval: division by an interval containing zero: " +
                            describe(x) + " / " + describe(y));
    // Boost's operator/ tests zero_in(y) before its rounding object exists, where a caller's
    // denormals-are-zero bit could fool it; div_non_zero opens the rounding object first.
    return checked_result(boost::numeric::interval_lib::detail::div_non_zero(x.boost(), y.boost()), "/", x, y);
}
inline Interval operator-(const Interval& x) noexcept { return Interval::unchecked(-x.boost()); }
inline Interval& Interval::operator+=(const Interval& y) { return *this = *this + y; }
inline Interval& Interval::operator-=(const Interval& y) { return *this = *this - y; }
inline Interval& Interval::operator*=(const Interval& y) { return *this = *this * y; }
inline Interval& Interval::operator/=(const Interval& y) { return *this = *this / y; }
// <<Add a product in one rounding object>>
#line 814 "lit/interval.nw"
inline void add_product(Interval& acc, const Interval& x, const Interval& y) {
    if (is_bounded(acc) && is_bounded(x) && is_bounded(y)) [[likely]] {
        const BoostInterval r = detail::endpoint_product(x.boost(), y.boost(), acc.boost());
        if (std::isfinite(r.lower()) && std::isfinite(r.upper())) [[likely]] {
            acc = Interval::unchecked(r);
            return;
        }
    }
    acc += x * y;                                 // names the operands if it fails
}
// <<Mix intervals with doubles>>
#line 889 "lit/interval.nw"
inline Interval operator+(const Interval& x, double y) { return x + Interval(y); }
inline Interval operator+(double x, const Interval& y) { return Interval(x) + y; }
inline Interval operator-(const Interval& x, double y) { return x - Interval(y); }
inline Interval operator-(double x, const Interval& y) { return Interval(x) - y; }
inline Interval operator*(const Interval& x, double y) { return x * Interval(y); }
inline Interval operator*(double x, const Interval& y) { return Interval(x) * y; }
inline Interval operator/(const Interval& x, double y) { return x / Interval(y); }
inline Interval operator/(double x, const Interval& y) { return Interval(x) / y; }
inline Interval operator+(const Interval& x) { return x; }
// <<Compare intervals as sets>>
#line 905 "lit/interval.nw"
inline bool operator==(const Interval& x, const Interval& y) noexcept {
    return detail::same(x.lower(), y.lower()) && detail::same(x.upper(), y.upper());
}
inline bool certainly_less(const Interval& x, const Interval& y) noexcept {
    return detail::lt(x.upper(), y.lower());
}
inline bool possibly_less(const Interval& x, const Interval& y) noexcept {
    return detail::lt(x.lower(), y.upper());
}
inline bool certainly_positive(const Interval& x) noexcept { return detail::lt(0.0, x.lower()); }
inline bool certainly_negative(const Interval& x) noexcept { return detail::lt(x.upper(), 0.0); }
// <<Define a rounding scope for loops of products>>
#line 845 "lit/interval.nw"
#if defined(__x86_64__) && defined(__SSE2_MATH__)
class UpwardScope {
public:
    UpwardScope() noexcept {
        asm volatile("stmxcsr %0" : "=m"(saved_));
        const unsigned w = (saved_ & ~detail::MxcsrRounding::kClear) | detail::MxcsrRounding::kUp;
        changed_ = w != saved_;
        if (changed_) asm volatile("ldmxcsr %0" : : "m"(w));
    }
    ~UpwardScope() {
        if (changed_) asm volatile("ldmxcsr %0" : : "m"(saved_));
    }
    UpwardScope(const UpwardScope&) = delete;
    UpwardScope& operator=(const UpwardScope&) = delete;
    
// <<Accumulate a product in round-up mode>>
#line 872 "lit/interval.nw"
void fma(Interval& acc, const Interval& x, const Interval& y) const {   // acc += x y
    if (is_bounded(acc) && is_bounded(x) && is_bounded(y)) [[likely]] {
        const auto [lo, hi] = detail::upward_endpoint_products(x.lower(), x.upper(), y.lower(),
                                                               y.upper(), acc.lower(), acc.upper());
        if (std::isfinite(lo) && std::isfinite(hi)) [[likely]] {
            acc = Interval::unchecked(BoostInterval(lo, hi, true));
            return;
        }
    }
    acc += x * y;                                 // checked, in its own rounding object
}
#line 860 "lit/interval.nw"
private:
    unsigned saved_;
    bool changed_;
};
#else
struct UpwardScope {
    void fma(Interval& acc, const Interval& x, const Interval& y) const { add_product(acc, x, y); }
};
#endif
// <<Define measures of intervals>>
#line 930 "lit/interval.nw"
inline double mid(const Interval& x) {
    if (!is_bounded(x))
        throw IntervalError("verimob::mid: unbounded interval " + describe(x));
    const detail::IeeeScope ieee;
    const double m = 0.5 * x.lower() + 0.5 * x.upper();   // no overflow; exact halving
    return detail::max_of(x.lower(), detail::min_of(m, x.upper()));
}
inline double width(const Interval& x) noexcept {          // rounded up; +inf if it overflows
    detail::Rounding rnd;
    return rnd.sub_up(x.upper(), x.lower());
}
inline double rad(const Interval& x) {
    const double m = mid(x);
    detail::Rounding rnd;
    return detail::max_of(rnd.sub_up(m, x.lower()), rnd.sub_up(x.upper(), m));
}
inline double mag(const Interval& x) noexcept {
    return detail::max_of(detail::magnitude(x.lower()), detail::magnitude(x.upper()));
}
inline double mig(const Interval& x) noexcept {
    if (detail::le(x.lower(), 0.0) && detail::le(0.0, x.upper())) return 0.0;
    return detail::min_of(detail::magnitude(x.lower()), detail::magnitude(x.upper()));
}
// <<Define set operations on intervals>>
#line 965 "lit/interval.nw"
inline Interval hull(const Interval& x, const Interval& y) {
    return Interval(detail::min_of(x.lower(), y.lower()), detail::max_of(x.upper(), y.upper()));
}
inline std::optional<Interval> intersect(const Interval& x, const Interval& y) {
    const double lo = detail::max_of(x.lower(), y.lower()), hi = detail::min_of(x.upper(), y.upper());
    if (detail::lt(hi, lo)) return std::nullopt;
    return Interval(lo, hi);
}
inline bool contains(const Interval& x, double v) noexcept {
    return !std::isnan(v) && detail::le(x.lower(), v) && detail::le(v, x.upper());
}
inline bool subset(const Interval& x, const Interval& y) noexcept {       // x within y
    return detail::le(y.lower(), x.lower()) && detail::le(x.upper(), y.upper());
}
inline bool interior(const Interval& x, const Interval& y) noexcept {     // x within int(y)
    return detail::lt(y.lower(), x.lower()) && detail::lt(x.upper(), y.upper());
}
inline bool is_point(const Interval& x) noexcept { return detail::same(x.lower(), x.upper()); }
inline std::pair<Interval, Interval> bisect(const Interval& x) {
    const double m = mid(x);
    return {Interval(x.lower(), m), Interval(m, x.upper())};
}

#line 75 "lit/interval.nw"
namespace detail {
// <<Parse one decimal number with MPFR in one direction>>
#line 1730 "lit/interval.nw"
// Parses a number starting at s[pos] (after blanks), rounding in direction rnd; advances pos.
inline double parse_decimal(const std::string& s, std::size_t& pos, mpfr_rnd_t rnd) {
    MpfrScratch& m = mpfr_scratch();
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    const char* begin = s.c_str() + pos;
    char* end = nullptr;
    mpfr_strtofr(m.res, begin, &end, 10, rnd);
    if (end == begin || !mpfr_number_p(m.res) || std::isalpha(static_cast<unsigned char>(*begin)))
        throw IntervalError("verimob::Interval: not a decimal number at position " +
                            std::to_string(pos) + " of \"" + s + "\"");
    pos += static_cast<std::size_t>(end - begin);
    return mpfr_get_d(m.res, rnd);
}
// <<Decide the order of two decimals as written>>
#line 1754 "lit/interval.nw"
// true if the decimal at s[lo_at] is larger than the one at s[hi_at] (exactly, as written)
inline bool decimals_inverted(const std::string& s, std::size_t lo_at, std::size_t hi_at) {
    const mpfr_prec_t prec = static_cast<mpfr_prec_t>(64 + 4 * s.size());
    mpfr_t a, b;
    mpfr_inits2(prec, a, b, static_cast<mpfr_ptr>(nullptr));
    mpfr_strtofr(a, s.c_str() + lo_at, nullptr, 10, MPFR_RNDN);
    mpfr_strtofr(b, s.c_str() + hi_at, nullptr, 10, MPFR_RNDN);
    const bool inverted = mpfr_greater_p(a, b) != 0;
    mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
    return inverted;
}
// <<Format a bound rounded outward>>
#line 1828 "lit/interval.nw"
inline std::string format_bound(double x, int digits, bool up) {
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    const IeeeScope ieee;
    MpfrScratch& m = mpfr_scratch();
    mpfr_set_d(m.arg, x, MPFR_RNDN);
    char buf[64];
    mpfr_snprintf(buf, sizeof buf, up ? "%.*RUe" : "%.*RDe", digits - 1, m.arg);
    return buf;
}
#line 79 "lit/interval.nw"
}  // namespace detail
// <<Print an interval rounded outward>>
#line 1840 "lit/interval.nw"
inline std::string to_string(const Interval& x, int digits = 17) {
    digits = std::clamp(digits, 1, 40);
    return "[" + detail::format_bound(x.lower(), digits, false) + ", " +
           detail::format_bound(x.upper(), digits, true) + "]";
}
inline std::string describe(const Interval& x) { return to_string(x, 17); }
inline std::ostream& operator<<(std::ostream& os, const Interval& x) {
    const auto p = os.precision();
    return os << to_string(x, p > 0 && p != 6 ? static_cast<int>(p) : 17);
}
// <<Parse a decimal number or interval>>
#line 1768 "lit/interval.nw"
inline Interval::Interval(std::string_view text) : b_(0.0, 0.0) {
    const detail::IeeeScope ieee;                  // MPFR converts with floating-point instructions
    const std::string s(text);
    std::size_t pos = 0;
    auto skip_blanks = [&] { while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos; };
    auto expect = [&](char c) {
        skip_blanks();
        if (pos >= s.size() || s[pos] != c)
            throw IntervalError(std::string("verimob::Interval: expected '") + c + "' at position " +
                                std::to_string(pos) + " of \"" + s + "\"");
        ++pos;
    };
    double lo, hi;
    skip_blanks();
    if (pos < s.size() && s[pos] == '[') {
        ++pos;
        const std::size_t lo_at = pos;
        lo = detail::parse_decimal(s, pos, MPFR_RNDD);
        expect(',');
        std::size_t p2 = pos;
        const std::size_t hi_at = pos;
        hi = detail::parse_decimal(s, p2, MPFR_RNDU);
        pos = p2;
        expect(']');
        if (detail::decimals_inverted(s, lo_at, hi_at))
            throw IntervalError("verimob::Interval: inverted bounds in \"" + s + "\"");
    } else {
        std::size_t p2 = pos;
        lo = detail::parse_decimal(s, pos, MPFR_RNDD);
        hi = detail::parse_decimal(s, p2, MPFR_RNDU);
    }
    skip_blanks();
    if (pos != s.size())
        throw IntervalError("verimob::Interval: trailing characters at position " +
                            std::to_string(pos) + " of \"" + s + "\"");
    check_bounds(lo, hi);
    b_ = BoostInterval(lo, hi, true);
}
// <<Define the interval literal>>
#line 1813 "lit/interval.nw"
inline namespace literals {
inline Interval operator""_iv(const char* digits) { return Interval(std::string_view(digits)); }
}

#line 84 "lit/interval.nw"
inline Interval pi_interval();
namespace detail {
// <<Enclose a monotone function of MPFR>>
#line 1011 "lit/interval.nw"
inline Interval increasing(MpfrFunction f, const Interval& x) {
    return Interval(directed_mpfr(f, x.lower(), MPFR_RNDD), directed_mpfr(f, x.upper(), MPFR_RNDU));
}
inline Interval decreasing(MpfrFunction f, const Interval& x) {
    return Interval(directed_mpfr(f, x.upper(), MPFR_RNDD), directed_mpfr(f, x.lower(), MPFR_RNDU));
}
inline void require_domain(bool ok, const char* fn, const Interval& x, const char* domain) {
    if (!ok)
        throw IntervalError(std::string("verimob::") + fn + ": argument " + describe(x) +
                            " is not inside the domain " + domain);
}
inline Interval checked_overflow(const Interval& r, const char* fn, const Interval& x) {
    if (!is_bounded(r) && is_bounded(x))
        throw IntervalError(std::string("verimob::") + fn + ": overflow for argument " + describe(x));
    return r;
}
// <<Decide whether an interval may contain a point of a periodic grid>>
#line 1219 "lit/interval.nw"
// true if [x] may contain (a + b k) pi for some integer k (never a false "no")
inline bool may_contain_grid_point_mpfr(const Interval& x, double a, double b) {
    int e = 0;
    std::frexp(mag(x), &e);
    const mpfr_prec_t prec = static_cast<mpfr_prec_t>(std::max(e, 0) + 128);
    mpfr_t pi_lo, pi_hi, q_lo, q_hi;
    mpfr_inits2(prec, pi_lo, pi_hi, q_lo, q_hi, static_cast<mpfr_ptr>(nullptr));
    mpfr_const_pi(pi_lo, MPFR_RNDD);
    mpfr_const_pi(pi_hi, MPFR_RNDU);
    mpfr_set_d(q_lo, x.lower(), MPFR_RNDN);                   // exact
    mpfr_set_d(q_hi, x.upper(), MPFR_RNDN);
    mpfr_div(q_lo, q_lo, mpfr_sgn(q_lo) >= 0 ? pi_hi : pi_lo, MPFR_RNDD);   // <= lower / pi
    mpfr_div(q_hi, q_hi, mpfr_sgn(q_hi) >= 0 ? pi_lo : pi_hi, MPFR_RNDU);   // >= upper / pi
    mpfr_sub_d(q_lo, q_lo, a, MPFR_RNDD);
    mpfr_sub_d(q_hi, q_hi, a, MPFR_RNDU);
    mpfr_div_d(q_lo, q_lo, b, MPFR_RNDD);
    mpfr_div_d(q_hi, q_hi, b, MPFR_RNDU);
    mpfr_ceil(q_lo, q_lo);
    mpfr_floor(q_hi, q_hi);
    const bool maybe = mpfr_lessequal_p(q_lo, q_hi) != 0;
    mpfr_clears(pi_lo, pi_hi, q_lo, q_hi, static_cast<mpfr_ptr>(nullptr));
    return maybe;
}
inline bool may_contain_grid_point(const Interval& x, double a, double b) {
    if (!(mag(x) < 0x1p20)) return may_contain_grid_point_mpfr(x, a, b);   // x - c may overflow
    const Interval p = pi_interval(), c = a * p, period = b * p;
    const double k_lo = std::ceil(((Interval(x.lower()) - c) / period).lower());
    const double k_hi = std::floor(((Interval(x.upper()) - c) / period).upper());
    return k_lo <= k_hi;                                   // the double quotients are accurate here
}
// <<Bound a negative integer power without overflowing on the way>>
#line 1110 "lit/interval.nw"
// x^m for x >= 0, m >= 1, with every product rounded down (up = false) or up
inline double directed_power(double x, unsigned long long m, bool up) {
    Rounding rnd;
    double result = 1.0, base = x;
    for (;;) {
        if (m & 1u) result = up ? rnd.mul_up(result, base) : rnd.mul_down(result, base);
        m >>= 1;
        if (m == 0) return result;
        base = up ? rnd.mul_up(base, base) : rnd.mul_down(base, base);
    }
}
inline double reciprocal_power(double base, unsigned long long m, bool up) {   // base^-m, base > 0
    Rounding rnd;
    if (!lt(base, 1.0)) return directed_power(up ? rnd.div_up(1.0, base) : rnd.div_down(1.0, base), m, up);
    const double p = directed_power(base, m, !up);
    return up ? rnd.div_up(1.0, p) : rnd.div_down(1.0, p);
}
// <<Bound a negative integer power without overflowing on the way>>
#line 1130 "lit/interval.nw"
inline Interval negative_power(const Interval& x, int n) {
    if (contains(x, 0.0))
        throw IntervalError("verimob::pow: x^" + std::to_string(n) + " of an interval containing zero: " +
                            describe(x));
    const unsigned long long m = static_cast<unsigned long long>(-static_cast<long long>(n));
    const double lo = reciprocal_power(mag(x), m, false), hi = reciprocal_power(mig(x), m, true);
    const bool negative = lt(x.upper(), 0.0) && (m & 1u);
    const Interval r = negative ? Interval(-hi, -lo) : Interval(lo, hi);
    if (!is_bounded(r) && is_bounded(x))
        throw IntervalError("verimob::pow: overflow in " + describe(x) + " ^ " + std::to_string(n));
    return r;
}
// <<Compute the constants of the fast sine once>>
#line 1424 "lit/interval.nw"
// pi/2 = p[0] + p[1] + p[2] + tau, tau in [tau_lo, tau_hi], each p[i] a 32-bit number;
// sin_up[j] >= (-1)^j / (2j+1)!, sin_neg[j] >= -(-1)^j / (2j+1)!; likewise cos_* with (2j)!.
struct TrigConstants {
    static constexpr int terms = 9;
    double p[3], tau_lo, tau_hi;
    double sin_up[terms], sin_neg[terms], cos_up[terms], cos_neg[terms];
    double inverse_factorial_up[2 * terms + 2];            // >= 1/n!
};
inline TrigConstants make_trig_constants() {
    const IeeeScope ieee;
    TrigConstants c{};
    mpfr_t lo, hi, part, q, f;
    mpfr_inits2(256, lo, hi, static_cast<mpfr_ptr>(nullptr));
    mpfr_init2(part, 32); mpfr_init2(q, 53); mpfr_init2(f, 64);
    mpfr_const_pi(lo, MPFR_RNDD); mpfr_div_2ui(lo, lo, 1, MPFR_RNDD);       // lo <= pi/2 <= hi
    mpfr_const_pi(hi, MPFR_RNDU); mpfr_div_2ui(hi, hi, 1, MPFR_RNDU);
    for (double& p : c.p) {
        mpfr_set(part, lo, MPFR_RNDN);                     // 32 bits of what is left
        p = mpfr_get_d(part, MPFR_RNDN);                   // exact
        mpfr_sub(lo, lo, part, MPFR_RNDD);                 // exact, rounded down for safety
        mpfr_sub(hi, hi, part, MPFR_RNDU);
    }
    c.tau_lo = mpfr_get_d(lo, MPFR_RNDD);
    c.tau_hi = mpfr_get_d(hi, MPFR_RNDU);
    mpfr_set_ui(f, 1, MPFR_RNDN);
    for (int n = 0; n < 2 * TrigConstants::terms + 2; ++n) {
        if (n > 1) mpfr_mul_ui(f, f, static_cast<unsigned long>(n), MPFR_RNDN);   // n! < 2^64: exact
        mpfr_ui_div(q, 1, f, MPFR_RNDU);
        c.inverse_factorial_up[n] = mpfr_get_d(q, MPFR_RNDN);                  // exact
        const double up = c.inverse_factorial_up[n];
        mpfr_ui_div(q, 1, f, MPFR_RNDD);
        const double down = mpfr_get_d(q, MPFR_RNDN);                          // down <= 1/n! <= up
        const int j = n / 2;
        if (j >= TrigConstants::terms) continue;
        double* plus = n % 2 ? c.sin_up : c.cos_up;
        double* minus = n % 2 ? c.sin_neg : c.cos_neg;
        plus[j] = j % 2 ? -down : up;                      // >= (-1)^j / n!
        minus[j] = j % 2 ? up : -down;                     // >= -(-1)^j / n!
    }
    mpfr_clears(lo, hi, static_cast<mpfr_ptr>(nullptr));
    mpfr_clear(part); mpfr_clear(q); mpfr_clear(f);
    return c;
}
inline const TrigConstants& trig_constants() {
    static const TrigConstants c = make_trig_constants();
    return c;
}
// <<Hide values from the compiler in a rounding window>>
#line 1477 "lit/interval.nw"
#if defined(__x86_64__) && defined(__SSE2_MATH__)
inline void opaque(double& a, double& b) noexcept { asm volatile("" : "+x"(a), "+x"(b)); }
inline void opaque(double& a, double& b, double& c) noexcept {
    asm volatile("" : "+x"(a), "+x"(b), "+x"(c));
}
#endif
// <<Bound the reduced argument from above in round-up mode>>
#line 1488 "lit/interval.nw"
// >= x - k pi/2 for the integer k = -nk; round-up mode, |k| < 2^20 (the products k p_i are exact)
inline double reduced_up(const TrigConstants& c, double x, double nk) noexcept {
    const double t = x + nk * c.p[0], t2 = nk * c.p[1];
    const double tail = std::max(nk * c.tau_lo, nk * c.tau_hi);
    if (lt(magnitude(t), 0x1p5 * magnitude(t2))) return ((t + t2) + nk * c.p[2]) + tail;   // near k pi/2
    return t + (t2 + (nk * c.p[2] + tail));                          // elsewhere: one rounding of r
}
// <<Bound a polynomial in a non-negative variable from above>>
#line 1501 "lit/interval.nw"
// >= sum_{j < terms} a_j s^j for s in [s_lo, s_hi], s_lo >= 0, given b[j] >= a_j; round-up mode
inline double polynomial_up(const double* b, int terms, double s_lo, double s_hi) noexcept {
    double q = b[terms - 1];
    for (int j = terms - 2; j >= 0; --j) q = b[j] + std::max(s_lo * q, s_hi * q);
    return q;
}
// <<Bound a product of two intervals in round-up mode>>
#line 1516 "lit/interval.nw"
#if defined(__x86_64__) && defined(__SSE2_MATH__)
// For a in [-an, au], b in [-bn, bu]: u >= ab and n >= -ab; round-up mode
inline void product_up(double an, double au, double bn, double bu, double& n, double& u) noexcept {
    double al = -an, aun = -au, bl = -bn;                  // exact negations, hidden
    opaque(al, aun, bl);
    u = std::max(std::max(an * bn, au * bu), std::max(al * bu, au * bl));
    n = std::max(std::max(al * bn, aun * bu), std::max(an * bu, au * bn));
}
#endif
// <<Enclose the sine of a double in one round-up window>>
#line 1546 "lit/interval.nw"
// lo <= sin(x + quarter_turns pi/2) <= hi; every integer j with x <= j pi/2 is >= above,
// every j with j pi/2 <= x is <= below; placed = false if above and below are not known.
struct SineBounds {
    double lo, hi;
    long long above, below;
    bool placed;
};
#if defined(__x86_64__) && defined(__SSE2_MATH__)
// For |x| <= 2^20; see the text
inline SineBounds sine_bounds_fast(double x, int quarter_turns, int terms = TrigConstants::terms) noexcept {
    const TrigConstants& c = trig_constants();
    double n, u;                                           // the result is [-n, u]
    SineBounds b{};
    {
        const UpwardScope up;
        
// <<Reduce the argument and find the quadrant>>
#line 1587 "lit/interval.nw"
double xp = x, xn = -x;
opaque(xp, xn);
const double t = xp * 0x1.45f306dc9c883p-1;                // x * fl(2/pi); any integer k is correct
double kp = static_cast<double>(static_cast<long long>(t + std::copysign(0.5, t))), kn = -kp;
opaque(kp, kn);
const double rn = reduced_up(c, xn, kp), ru = reduced_up(c, xp, kn);   // r in [-rn, ru]
const int q = static_cast<int>((static_cast<long long>(kp) + quarter_turns) & 3);
#line 1562 "lit/interval.nw"
        
// <<Enclose the square of the reduced argument>>
#line 1597 "lit/interval.nw"
const double M = std::max(magnitude(rn), magnitude(ru));                 // |r| <= M
double m = rn < 0.0 ? magnitude(rn) : ru < 0.0 ? magnitude(ru) : 0.0, mn = -m;   // mig r
opaque(m, mn);
const double s_lo = -(mn * m), s_hi = M * M;                            // r^2 in [s_lo, s_hi]
#line 1563 "lit/interval.nw"
        if (q % 2 == 0) {                                  // sin r = r P(s) + rho
            const double pu = polynomial_up(c.sin_up, terms, s_lo, s_hi);
            const double pn = polynomial_up(c.sin_neg, terms, s_lo, s_hi);
            product_up(rn, ru, pn, pu, n, u);
        } else {                                           // cos r = P(s) + rho
            u = polynomial_up(c.cos_up, terms, s_lo, s_hi);
            n = polynomial_up(c.cos_neg, terms, s_lo, s_hi);
        }
        
// <<Add the Lagrange remainder>>
#line 1608 "lit/interval.nw"
const int degree = 2 * terms + (q % 2 == 0 ? 1 : 0);      // of the first omitted term
double e = degree % 2 ? M : 1.0;
for (int i = 0; i < degree / 2; ++i) e *= s_hi;
e *= c.inverse_factorial_up[degree];                      // >= |r|^degree / degree!
n += e;
u += e;
#line 1572 "lit/interval.nw"
        if (q >= 2) std::swap(n, u);                       // -sin r or -cos r
        opaque(n, u);
        const long long k = static_cast<long long>(kp);
        b.above = rn >= 0.0 ? k : k + 1;
        b.below = ru >= 0.0 ? k : k - 1;
        b.placed = M < 1.5;
    }
    b.lo = -n;
    b.hi = u;
    return b;
}
#endif
// <<Choose between the fast enclosure and MPFR>>
#line 1621 "lit/interval.nw"
// Bounds of sin x (quarter_turns = 0) or cos x (quarter_turns = 1) at a double x
inline SineBounds sine_bounds(double x, int quarter_turns) {
#if defined(__x86_64__) && defined(__SSE2_MATH__)
    if (le(magnitude(x), 0x1p20)) return sine_bounds_fast(x, quarter_turns);
#endif
    const MpfrFunction f = quarter_turns == 0 ? mpfr_sin : mpfr_cos;
    return {directed_mpfr(f, x, MPFR_RNDD), directed_mpfr(f, x, MPFR_RNDU), 0, 0, false};
}
#line 96 "lit/interval.nw"
}  // namespace detail
// <<Define the monotone elementary functions>>
#line 1030 "lit/interval.nw"
inline Interval exp(const Interval& x) {
    const detail::IeeeScope ieee;
    return detail::checked_overflow(detail::increasing(mpfr_exp, x), "exp", x);
}
inline Interval log(const Interval& x) {
    const detail::IeeeScope ieee;
    detail::require_domain(x.lower() > 0.0, "log", x, "(0, inf)");
    return detail::increasing(mpfr_log, x);
}
inline Interval atan(const Interval& x) {
    const detail::IeeeScope ieee;
    return detail::increasing(mpfr_atan, x);
}
inline Interval asin(const Interval& x) {
    const detail::IeeeScope ieee;
    detail::require_domain(x.lower() >= -1.0 && x.upper() <= 1.0, "asin", x, "[-1, 1]");
    return detail::increasing(mpfr_asin, x);
}
inline Interval acos(const Interval& x) {
    const detail::IeeeScope ieee;
    detail::require_domain(x.lower() >= -1.0 && x.upper() <= 1.0, "acos", x, "[-1, 1]");
    return detail::decreasing(mpfr_acos, x);
}
// <<Define the algebraic functions>>
#line 1076 "lit/interval.nw"
inline Interval sqrt(const Interval& x) {
    detail::require_domain(detail::le(0.0, x.lower()), "sqrt", x, "[0, inf)");
    return Interval::unchecked(boost::numeric::sqrt(x.boost()));
}
inline Interval sqr(const Interval& x) {
    return checked_result(boost::numeric::square(x.boost()), "^2", x, Interval(2.0));
}
inline Interval abs(const Interval& x) noexcept {
    if (detail::le(0.0, x.lower())) return x;
    if (detail::le(x.upper(), 0.0)) return -x;
    return Interval::unchecked(BoostInterval(0.0, detail::max_of(detail::magnitude(x.lower()), x.upper()), true));
}
inline Interval pow(const Interval& x, int n) {
    if (n == 0) return Interval(1.0);                               // x^0 = 1, also 0^0
    if (n < 0) return detail::negative_power(x, n);
    return checked_result(boost::numeric::pow(x.boost(), n), "^", x, Interval(double(n)));
}
// <<Define the real power>>
#line 1154 "lit/interval.nw"
inline Interval pow(const Interval& x, const Interval& y) {
    const detail::IeeeScope ieee;
    detail::require_domain(x.lower() > 0.0 || (x.lower() == 0.0 && y.lower() > 0.0), "pow", x,
                           "(0, inf), or [0, inf) for a positive exponent");
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    detail::MpfrScratch& s = detail::mpfr_scratch();
    mpfr_t e; mpfr_init2(e, 53);
    for (double b : {x.lower(), x.upper()})
        for (double p : {y.lower(), y.upper()}) {
            mpfr_set_d(s.arg, b, MPFR_RNDN); mpfr_set_d(e, p, MPFR_RNDN);
            mpfr_pow(s.res, s.arg, e, MPFR_RNDD); lo = std::min(lo, mpfr_get_d(s.res, MPFR_RNDD));
            mpfr_pow(s.res, s.arg, e, MPFR_RNDU); hi = std::max(hi, mpfr_get_d(s.res, MPFR_RNDU));
        }
    mpfr_clear(e);
    const Interval r(lo, hi);
    if (!is_bounded(r) && is_bounded(x) && is_bounded(y))
        throw IntervalError("verimob::pow: overflow for " + describe(x) + " ^ " + describe(y));
    return r;
}
// Without this overload pow(x, 2.5) would convert 2.5 to the int 2 and pick pow(x, int).
inline Interval pow(const Interval& x, double y) { return pow(x, Interval(y)); }
// <<Define sine, cosine and tangent>>
#line 1648 "lit/interval.nw"
namespace detail {
// some j in [first, last] with j = residue (mod 4)?
inline bool has_residue(long long first, long long last, long long residue) noexcept {
    return first + ((residue - first) & 3) <= last;
}
// sin (quarter_turns = 0) or cos (1) of a bounded interval
inline Interval sine_of_interval(const Interval& x, int quarter_turns) {
    const SineBounds a = sine_bounds(x.lower(), quarter_turns);
    const SineBounds b = is_point(x) ? a : sine_bounds(x.upper(), quarter_turns);
    double lo = std::min(a.lo, b.lo), hi = std::max(a.hi, b.hi);
    bool max_inside, min_inside;
    if (a.placed && b.placed) {
        max_inside = has_residue(a.above, b.below, 1 - quarter_turns);
        min_inside = has_residue(a.above, b.below, 3 - quarter_turns);
    } else {
        max_inside = may_contain_grid_point(x, quarter_turns == 0 ? 0.5 : 0.0, 2.0);
        min_inside = may_contain_grid_point(x, quarter_turns == 0 ? -0.5 : 1.0, 2.0);
    }
    if (max_inside) hi = 1.0;
    if (min_inside) lo = -1.0;
    return Interval(std::max(lo, -1.0), std::min(hi, 1.0));
}
inline bool wider_than_a_period(const Interval& x) noexcept {      // a shortcut, see the text
    return !(x.upper() - x.lower() < 0x1.921fb54442d18p+2);           // fl(2 pi) < 2 pi
}
}  // namespace detail
inline Interval sin(const Interval& x) {
    const detail::IeeeScope ieee;
    if (!is_bounded(x) || detail::wider_than_a_period(x)) return Interval(-1.0, 1.0);
    return detail::sine_of_interval(x, 0);
}
inline Interval cos(const Interval& x) {
    const detail::IeeeScope ieee;
    if (!is_bounded(x) || detail::wider_than_a_period(x)) return Interval(-1.0, 1.0);
    return detail::sine_of_interval(x, 1);
}
// <<Define sine, cosine and tangent>>
#line 1691 "lit/interval.nw"
inline Interval tan(const Interval& x) {
    const detail::IeeeScope ieee;
    if (!is_bounded(x) || detail::may_contain_grid_point(x, 0.5, 1.0))
        throw IntervalError("verimob::tan: argument " + describe(x) + " may contain a pole pi/2 + k pi");
    return detail::increasing(mpfr_tan, x);
}
// <<Define the enclosure of pi>>
#line 1703 "lit/interval.nw"
inline Interval pi_interval() {
    static const Interval p = [] {
        const detail::IeeeScope ieee;
        mpfr_t x; mpfr_init2(x, 53);
        mpfr_const_pi(x, MPFR_RNDD); const double lo = mpfr_get_d(x, MPFR_RNDD);
        mpfr_const_pi(x, MPFR_RNDU); const double hi = mpfr_get_d(x, MPFR_RNDU);
        mpfr_clear(x);
        return Interval(lo, hi);
    }();
    return p;
}
// <<Teach Verimob the interval>>
#line 1870 "lit/interval.nw"
template <> struct ScalarTraits<Interval> {
    using value_type = double;
    static constexpr bool is_enclosure = true;
    static double midpoint(const Interval& x) { return mid(x); }
    static bool known_zero(const Interval& x) noexcept {
        return detail::is_zero(x.lower()) && detail::is_zero(x.upper());
    }
    static bool is_finite(const Interval& x) noexcept { return is_bounded(x); }
    static Interval decimal(std::string_view text) { return Interval(text); }
    static Interval pi() { return pi_interval(); }
    static Interval from_interval(const Interval& x) { return x; }
};
inline double ScalarTraits<double>::from_interval(const Interval& x) { return mid(x); }
inline long double ScalarTraits<long double>::from_interval(const Interval& x) {
    return 0.5L * static_cast<long double>(x.lower()) + 0.5L * static_cast<long double>(x.upper());
}
static_assert(Scalar<long double>);
static_assert(Scalar<Interval>);

#line 104 "lit/interval.nw"
}  // namespace verimob
