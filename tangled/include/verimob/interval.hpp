// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 711 "lit/interval.nw"
// verimob/interval.hpp — verified interval arithmetic over double.
#pragma once
#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include <boost/numeric/interval.hpp>
#include <mpfr.h>

#include "verimob/scalar.hpp"

namespace verimob {

namespace detail {
#line 99 "lit/interval.nw"
namespace bi = boost::numeric::interval_lib;
using Rounding = bi::save_state<bi::rounded_arith_std<double>>;
using BoostInterval =
    boost::numeric::interval<double, bi::policies<Rounding, bi::checking_base<double>>>;
#line 141 "lit/interval.nw"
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
    MpfrScratch& s = mpfr_scratch();
    mpfr_set_d(s.arg, x, MPFR_RNDN);   // exact: every double has <= 53 bits
    f(s.res, s.arg, rnd);
    return mpfr_get_d(s.res, rnd);
}
#line 733 "lit/interval.nw"
}  // namespace detail
using detail::BoostInterval;

#line 180 "lit/interval.nw"
class IntervalError : public std::domain_error {
public:
    using std::domain_error::domain_error;
};

#line 738 "lit/interval.nw"
class Interval {
#line 195 "lit/interval.nw"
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
#line 216 "lit/interval.nw"
private:
    struct Unchecked {};
    Interval(const BoostInterval& b, Unchecked) noexcept : b_(b) {}
    static void check_bounds(double lo, double hi) {
        if (std::isnan(lo) || std::isnan(hi))
            throw IntervalError("verimob::Interval: NaN bound in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
        if (!(lo <= hi))
            throw IntervalError("verimob::Interval: inverted bounds, lower " + std::to_string(lo) +
                                " > upper " + std::to_string(hi));
        if (lo == HUGE_VAL || hi == -HUGE_VAL)
            throw IntervalError("verimob::Interval: [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "] contains no real number");
    }
    BoostInterval b_;
#line 244 "lit/interval.nw"
public:
    // For results that are valid by construction (Boost's negation, sqrt, abs).
    static Interval unchecked(const BoostInterval& b) noexcept { return Interval(b, Unchecked{}); }
    Interval& operator+=(const Interval& y);
    Interval& operator-=(const Interval& y);
    Interval& operator*=(const Interval& y);
    Interval& operator/=(const Interval& y);
#line 740 "lit/interval.nw"
};

#line 254 "lit/interval.nw"
inline std::string describe(const Interval& x);   // "[lo, hi]", rounded outward

inline bool is_bounded(const Interval& x) noexcept {
    return std::isfinite(x.lower()) && std::isfinite(x.upper());
}

inline Interval checked_result(const BoostInterval& r, const char* op, const Interval& x,
                               const Interval& y) {
    if (std::isfinite(r.lower()) && std::isfinite(r.upper())) [[likely]]
        return Interval::unchecked(r);
    if (std::isnan(r.lower()) || std::isnan(r.upper()))
        throw IntervalError(std::string("verimob::Interval: NaN in ") + describe(x) + " " + op +
                            " " + describe(y));
    if (is_bounded(x) && is_bounded(y))
        throw IntervalError(std::string("verimob::Interval: overflow in ") + describe(x) + " " +
                            op + " " + describe(y));
    return Interval::unchecked(r);
}
#line 281 "lit/interval.nw"
inline Interval operator+(const Interval& x, const Interval& y) {
    return checked_result(x.boost() + y.boost(), "+", x, y);
}
inline Interval operator-(const Interval& x, const Interval& y) {
    return checked_result(x.boost() - y.boost(), "-", x, y);
}
inline Interval operator*(const Interval& x, const Interval& y) {
    return checked_result(x.boost() * y.boost(), "*", x, y);
}
inline Interval operator/(const Interval& x, const Interval& y) {
    if (y.lower() <= 0.0 && y.upper() >= 0.0)
        throw IntervalError("verimob::Interval: division by an interval containing zero: " +
                            describe(x) + " / " + describe(y));
    return checked_result(x.boost() / y.boost(), "/", x, y);
}
inline Interval operator-(const Interval& x) noexcept { return Interval::unchecked(-x.boost()); }
inline Interval& Interval::operator+=(const Interval& y) { return *this = *this + y; }
inline Interval& Interval::operator-=(const Interval& y) { return *this = *this - y; }
inline Interval& Interval::operator*=(const Interval& y) { return *this = *this * y; }
inline Interval& Interval::operator/=(const Interval& y) { return *this = *this / y; }
#line 307 "lit/interval.nw"
inline Interval operator+(const Interval& x, double y) { return x + Interval(y); }
inline Interval operator+(double x, const Interval& y) { return Interval(x) + y; }
inline Interval operator-(const Interval& x, double y) { return x - Interval(y); }
inline Interval operator-(double x, const Interval& y) { return Interval(x) - y; }
inline Interval operator*(const Interval& x, double y) { return x * Interval(y); }
inline Interval operator*(double x, const Interval& y) { return Interval(x) * y; }
inline Interval operator/(const Interval& x, double y) { return x / Interval(y); }
inline Interval operator/(double x, const Interval& y) { return Interval(x) / y; }
inline Interval operator+(const Interval& x) { return x; }
#line 323 "lit/interval.nw"
inline bool operator==(const Interval& x, const Interval& y) noexcept {
    return x.lower() == y.lower() && x.upper() == y.upper();
}
inline bool certainly_less(const Interval& x, const Interval& y) noexcept {
    return x.upper() < y.lower();
}
inline bool possibly_less(const Interval& x, const Interval& y) noexcept {
    return x.lower() < y.upper();
}
inline bool certainly_positive(const Interval& x) noexcept { return x.lower() > 0.0; }
inline bool certainly_negative(const Interval& x) noexcept { return x.upper() < 0.0; }
#line 348 "lit/interval.nw"
inline double mid(const Interval& x) {
    if (!is_bounded(x))
        throw IntervalError("verimob::mid: unbounded interval " + describe(x));
    const double m = 0.5 * x.lower() + 0.5 * x.upper();   // no overflow; exact halving
    return std::clamp(m, x.lower(), x.upper());
}
inline double width(const Interval& x) { return (Interval(x.upper()) - x.lower()).upper(); }
inline double rad(const Interval& x) {
    const double m = mid(x);
    return std::max((Interval(m) - x.lower()).upper(), (Interval(x.upper()) - m).upper());
}
inline double mag(const Interval& x) noexcept {
    return std::max(std::fabs(x.lower()), std::fabs(x.upper()));
}
inline double mig(const Interval& x) noexcept {
    if (x.lower() <= 0.0 && x.upper() >= 0.0) return 0.0;
    return std::min(std::fabs(x.lower()), std::fabs(x.upper()));
}
#line 374 "lit/interval.nw"
inline Interval hull(const Interval& x, const Interval& y) {
    return Interval(std::min(x.lower(), y.lower()), std::max(x.upper(), y.upper()));
}
inline std::optional<Interval> intersect(const Interval& x, const Interval& y) {
    const double lo = std::max(x.lower(), y.lower()), hi = std::min(x.upper(), y.upper());
    if (lo > hi) return std::nullopt;
    return Interval(lo, hi);
}
inline bool contains(const Interval& x, double v) noexcept { return x.lower() <= v && v <= x.upper(); }
inline bool subset(const Interval& x, const Interval& y) noexcept {       // x within y
    return y.lower() <= x.lower() && x.upper() <= y.upper();
}
inline bool interior(const Interval& x, const Interval& y) noexcept {     // x within int(y)
    return y.lower() < x.lower() && x.upper() < y.upper();
}
inline bool is_point(const Interval& x) noexcept { return x.lower() == x.upper(); }
inline std::pair<Interval, Interval> bisect(const Interval& x) {
    const double m = mid(x);
    return {Interval(x.lower(), m), Interval(m, x.upper())};
}

#line 747 "lit/interval.nw"
namespace detail {
#line 605 "lit/interval.nw"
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
#line 676 "lit/interval.nw"
inline std::string format_bound(double x, int digits, bool up) {
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    MpfrScratch& m = mpfr_scratch();
    mpfr_set_d(m.arg, x, MPFR_RNDN);
    char buf[64];
    mpfr_snprintf(buf, sizeof buf, up ? "%.*RUe" : "%.*RDe", digits - 1, m.arg);
    return buf;
}
#line 750 "lit/interval.nw"
}  // namespace detail
#line 687 "lit/interval.nw"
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
#line 621 "lit/interval.nw"
inline Interval::Interval(std::string_view text) : b_(0.0, 0.0) {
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
        lo = detail::parse_decimal(s, pos, MPFR_RNDD);
        expect(',');
        std::size_t p2 = pos;
        hi = detail::parse_decimal(s, p2, MPFR_RNDU);
        pos = p2;
        expect(']');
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
#line 661 "lit/interval.nw"
inline namespace literals {
inline Interval operator""_iv(const char* digits) { return Interval(std::string_view(digits)); }
}

#line 755 "lit/interval.nw"
inline Interval pi_interval();
namespace detail {
#line 416 "lit/interval.nw"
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
#line 529 "lit/interval.nw"
// true if [x] may contain c + k*period for some integer k (never a false "no")
inline bool may_contain_grid_point(const Interval& x, const Interval& c, const Interval& period) {
    const double k_lo = std::ceil(((Interval(x.lower()) - c) / period).lower());
    const double k_hi = std::floor(((Interval(x.upper()) - c) / period).upper());
    return k_lo <= k_hi;
}
#line 759 "lit/interval.nw"
}  // namespace detail
#line 435 "lit/interval.nw"
inline Interval exp(const Interval& x) {
    return detail::checked_overflow(detail::increasing(mpfr_exp, x), "exp", x);
}
inline Interval log(const Interval& x) {
    detail::require_domain(x.lower() > 0.0, "log", x, "(0, inf)");
    return detail::increasing(mpfr_log, x);
}
inline Interval atan(const Interval& x) { return detail::increasing(mpfr_atan, x); }
inline Interval asin(const Interval& x) {
    detail::require_domain(x.lower() >= -1.0 && x.upper() <= 1.0, "asin", x, "[-1, 1]");
    return detail::increasing(mpfr_asin, x);
}
inline Interval acos(const Interval& x) {
    detail::require_domain(x.lower() >= -1.0 && x.upper() <= 1.0, "acos", x, "[-1, 1]");
    return detail::decreasing(mpfr_acos, x);
}
#line 463 "lit/interval.nw"
inline Interval sqrt(const Interval& x) {
    detail::require_domain(x.lower() >= 0.0, "sqrt", x, "[0, inf)");
    return Interval::unchecked(boost::numeric::sqrt(x.boost()));
}
inline Interval sqr(const Interval& x) {
    return checked_result(boost::numeric::square(x.boost()), "^2", x, Interval(2.0));
}
inline Interval abs(const Interval& x) noexcept {
    return Interval::unchecked(boost::numeric::abs(x.boost()));
}
inline Interval pow(const Interval& x, int n) {
    if (n < 0) return 1.0 / pow(x, -n);
    return checked_result(boost::numeric::pow(x.boost(), n), "^", x, Interval(double(n)));
}
#line 489 "lit/interval.nw"
inline Interval pow(const Interval& x, const Interval& y) {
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
    return detail::checked_overflow(Interval(lo, hi), "pow", x);
}
// Without this overload pow(x, 2.5) would convert 2.5 to the int 2 and pick pow(x, int).
inline Interval pow(const Interval& x, double y) { return pow(x, Interval(y)); }
#line 538 "lit/interval.nw"
inline Interval sin(const Interval& x) {
    const Interval p = pi_interval(), two_pi = 2.0 * p, half_pi = 0.5 * p;
    if (!is_bounded(x) || !certainly_less(Interval(width(x)), two_pi)) return Interval(-1.0, 1.0);
    double lo = std::min(detail::directed_mpfr(mpfr_sin, x.lower(), MPFR_RNDD),
                         detail::directed_mpfr(mpfr_sin, x.upper(), MPFR_RNDD));
    double hi = std::max(detail::directed_mpfr(mpfr_sin, x.lower(), MPFR_RNDU),
                         detail::directed_mpfr(mpfr_sin, x.upper(), MPFR_RNDU));
    if (detail::may_contain_grid_point(x, half_pi, two_pi)) hi = 1.0;
    if (detail::may_contain_grid_point(x, -half_pi, two_pi)) lo = -1.0;
    return Interval(std::max(lo, -1.0), std::min(hi, 1.0));
}
inline Interval cos(const Interval& x) {
    const Interval p = pi_interval(), two_pi = 2.0 * p;
    if (!is_bounded(x) || !certainly_less(Interval(width(x)), two_pi)) return Interval(-1.0, 1.0);
    double lo = std::min(detail::directed_mpfr(mpfr_cos, x.lower(), MPFR_RNDD),
                         detail::directed_mpfr(mpfr_cos, x.upper(), MPFR_RNDD));
    double hi = std::max(detail::directed_mpfr(mpfr_cos, x.lower(), MPFR_RNDU),
                         detail::directed_mpfr(mpfr_cos, x.upper(), MPFR_RNDU));
    if (detail::may_contain_grid_point(x, Interval(0.0), two_pi)) hi = 1.0;
    if (detail::may_contain_grid_point(x, p, two_pi)) lo = -1.0;
    return Interval(std::max(lo, -1.0), std::min(hi, 1.0));
}
#line 567 "lit/interval.nw"
inline Interval tan(const Interval& x) {
    const Interval p = pi_interval();
    if (!is_bounded(x) || detail::may_contain_grid_point(x, 0.5 * p, p))
        throw IntervalError("verimob::tan: argument " + describe(x) + " may contain a pole pi/2 + k pi");
    return detail::increasing(mpfr_tan, x);
}
#line 579 "lit/interval.nw"
inline Interval pi_interval() {
    static const Interval p = [] {
        mpfr_t x; mpfr_init2(x, 53);
        mpfr_const_pi(x, MPFR_RNDD); const double lo = mpfr_get_d(x, MPFR_RNDD);
        mpfr_const_pi(x, MPFR_RNDU); const double hi = mpfr_get_d(x, MPFR_RNDU);
        mpfr_clear(x);
        return Interval(lo, hi);
    }();
    return p;
}
#line 959 "lit/interval.nw"
template <> struct Constants<Interval> {
    static Interval decimal(std::string_view text) { return Interval(text); }
    static Interval pi() { return pi_interval(); }
};
static_assert(Scalar<double>);
static_assert(Scalar<Interval>);

#line 767 "lit/interval.nw"
}  // namespace verimob
