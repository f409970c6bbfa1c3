// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 1901 "lit/interval.nw"
// tests/support/big.hpp — 200-bit MPFR numbers for independent reference values.
#pragma once
#include <mpfr.h>
#include <string>
#include <utility>

namespace verimob::test {
constexpr mpfr_prec_t big_precision = 200;

class Big {
public:
    Big() { mpfr_init2(v_, big_precision); mpfr_set_zero(v_, 1); }
    Big(double x) { mpfr_init2(v_, big_precision); mpfr_set_d(v_, x, MPFR_RNDN); }   // exact
    explicit Big(const char* decimal) { mpfr_init2(v_, big_precision); mpfr_set_str(v_, decimal, 10, MPFR_RNDN); }
    Big(const Big& o) { mpfr_init2(v_, big_precision); mpfr_set(v_, o.v_, MPFR_RNDN); }
    Big& operator=(const Big& o) { mpfr_set(v_, o.v_, MPFR_RNDN); return *this; }
    ~Big() { mpfr_clear(v_); }
    mpfr_ptr get() { return v_; }
    mpfr_srcptr get() const { return v_; }
    double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }
    std::string str(int digits = 30) const {
        char buf[128]; mpfr_snprintf(buf, sizeof buf, "%.*Re", digits, v_); return buf;
    }
    template <class F> static Big apply(F f, const Big& a) { Big r; f(r.v_, a.v_, MPFR_RNDN); return r; }
    template <class F> static Big apply(F f, const Big& a, const Big& b) { Big r; f(r.v_, a.v_, b.v_, MPFR_RNDN); return r; }
private:
    mpfr_t v_;
};
// <<Define the arithmetic of 200-bit test numbers>>
#line 1935 "lit/interval.nw"
inline Big operator+(const Big& a, const Big& b) { return Big::apply(mpfr_add, a, b); }
inline Big operator-(const Big& a, const Big& b) { return Big::apply(mpfr_sub, a, b); }
inline Big operator*(const Big& a, const Big& b) { return Big::apply(mpfr_mul, a, b); }
inline Big operator/(const Big& a, const Big& b) { return Big::apply(mpfr_div, a, b); }
inline Big operator-(const Big& a) { return Big::apply(mpfr_neg, a); }
inline Big sqrt(const Big& a) { return Big::apply(mpfr_sqrt, a); }
inline Big exp(const Big& a) { return Big::apply(mpfr_exp, a); }
inline Big log(const Big& a) { return Big::apply(mpfr_log, a); }
inline Big sin(const Big& a) { return Big::apply(mpfr_sin, a); }
inline Big cos(const Big& a) { return Big::apply(mpfr_cos, a); }
inline Big tan(const Big& a) { return Big::apply(mpfr_tan, a); }
inline Big atan(const Big& a) { return Big::apply(mpfr_atan, a); }
inline Big asin(const Big& a) { return Big::apply(mpfr_asin, a); }
inline Big acos(const Big& a) { return Big::apply(mpfr_acos, a); }
inline Big sqr(const Big& a) { return a * a; }
inline Big abs(const Big& a) { return Big::apply(mpfr_abs, a); }
inline Big pow(const Big& a, const Big& b) { return Big::apply(mpfr_pow, a, b); }
inline Big pow(const Big& a, int n) { Big r; mpfr_pow_si(r.get(), a.get(), n, MPFR_RNDN); return r; }
inline Big big_pi() { Big r; mpfr_const_pi(r.get(), MPFR_RNDN); return r; }
inline int cmp(const Big& a, double d) { return mpfr_cmp_d(a.get(), d); }
inline int cmp(const Big& a, const Big& b) { return mpfr_cmp(a.get(), b.get()); }
inline bool operator<(const Big& a, const Big& b) { return cmp(a, b) < 0; }
// lo <= a <= hi, compared exactly
inline bool inside(const Big& a, double lo, double hi) { return cmp(a, lo) >= 0 && cmp(a, hi) <= 0; }
// <<Compute the pendulum's period in 200 bits>>
#line 1973 "lit/interval.nw"
inline Big agm(Big a, Big b) {
    for (int j = 0; j < 40 && !mpfr_equal_p(a.get(), b.get()); ++j) {
        const Big next_a = Big(0.5) * (a + b);
        b = sqrt(a * b);
        a = next_a;
    }
    return a;
}
inline Big elliptic_k(const Big& k) { return big_pi() / (Big(2.0) * agm(Big(1.0), sqrt(Big(1.0) - k * k))); }
inline Big pendulum_period(const Big& g, const Big& L, const Big& theta0) {
    return Big(4.0) * sqrt(L / g) * elliptic_k(sin(theta0 / Big(2.0)));
}
#line 1931 "lit/interval.nw"
}  // namespace verimob::test
