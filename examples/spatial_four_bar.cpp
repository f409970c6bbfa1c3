// Tangled from lit/closedloop.nw by notangle; do not edit: edit lit/closedloop.nw and run make tangle.
#line 1826 "lit/closedloop.nw"
// examples/spatial_four_bar.cpp — the paper's Table 7: M and F of the spatial four-bar, verified (lit/closedloop.nw).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mpfr.h>
#include "verimob/models/spatial_four_bar.hpp"
#include "support/book_values.hpp"
using namespace verimob;

// <<Evaluate M and F of the spatial four-bar in intervals>>
#line 1849 "lit/closedloop.nw"
std::string outward_fixed(const Interval& x, int decimals) {          // "[lo, hi]", rounded outward
    mpfr_t v;
    mpfr_init2(v, 64);
    char lo[64], hi[64];
    mpfr_set_d(v, x.lower(), MPFR_RNDN);                                 // exact: 64 >= 53 bits
    mpfr_snprintf(lo, sizeof lo, "%.*RDf", decimals, v);
    mpfr_set_d(v, x.upper(), MPFR_RNDN);
    mpfr_snprintf(hi, sizeof hi, "%.*RUf", decimals, v);
    mpfr_clear(v);
    return std::string("[") + lo + ", " + hi + "]";
}
struct Table7 { Interval M, F; double seconds; };
Table7 table7(const SpatialFourBarParams& p, const Interval& beta, const Interval& beta_d) {
    const auto start = std::chrono::steady_clock::now();
    const TMoMechanicalSystem<Interval> S = spatial_four_bar<Interval>(p);
    IVector q(1), qd(1);
    q << beta; qd << beta_d;
    IMatrix M; IVector F;
    S.equations(q, qd, Interval(0.0), M, F);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return {M(0, 0), F(0), s};
}
// <<Compare the constraint Jacobians of the elements and of AD>>
#line 1937 "lit/closedloop.nw"
struct Jacobians { IMatrix elements, ad; IVector closure; };
Jacobians jacobians(const SpatialFourBarParams& p) {
    const TMoMechanicalSystem<Interval> S = spatial_four_bar<Interval>(p);
    IVector q(1), zero(1);
    q << Interval("0.5"); zero << Interval(0.0);
    Workspace<Interval> ws = S.kinematics(q, zero, zero);
    const auto& solver = *S.chain().elements()[4];
    IVector theta(6);
    for (int i = 0; i < 6; ++i) theta(i) = ws[solver.variables_solved()[static_cast<std::size_t>(i)]].q;
    const SpatialFourBarClosure g{p};
    const IMatrix ad = value_and_jacobian(g, theta).second;
    
// <<Take the elements' Jacobian by unit-velocity passes of the open tree>>
#line 1957 "lit/closedloop.nw"
const TMoMechanicalSystem<Interval> open = spatial_four_bar<Interval>(p, false);
IVector qo(7), zo = IVector::Constant(7, Interval(0.0));
qo << Interval("0.5"), theta;
IMatrix elements(6, 6);
const TMoChord3DPosition<Interval> pos(open.frame_named("K7"), open.frame_named("K10"));
const TMoChordPlanePlane<Interval> xy(open.frame_named("K7"), open.frame_named("K10"), xAxis, yAxis),
    xz(open.frame_named("K7"), open.frame_named("K10"), xAxis, zAxis),
    yz(open.frame_named("K7"), open.frame_named("K10"), yAxis, zAxis);
for (int j = 0; j < 6; ++j) {
    IVector qd = zo;
    qd(j + 1) = Interval(1.0);
    const Workspace<Interval> w = open.kinematics(qo, qd, zo);
    const BaseMotion<Interval> A(w[open.frame_named("K7")]), B(w[open.frame_named("K10")]);
    Interval rates[6], second[6];
    pos.chord()->rates(A, B, rates, second);
    xy.chord()->rates(A, B, rates + 3, second + 3);
    xz.chord()->rates(A, B, rates + 4, second + 4);
    yz.chord()->rates(A, B, rates + 5, second + 5);
    for (int i = 0; i < 6; ++i) elements(i, j) = rates[i];
}
#line 1949 "lit/closedloop.nw"
    return {elements, ad, theta};
}
// <<Find the widest search box each operator proves>>
#line 1985 "lit/closedloop.nw"
struct Radius { double r = 0.0; int iterations = 0; double seconds = 0.0; };
Radius widest_proved(const SpatialFourBarClosure& g, const Eigen::VectorXd& centre, NonlinearMethod method) {
    for (int k = 0; k <= 30; ++k) {
        const double r = std::ldexp(1.0, -k);
        const IVector X = centre.cast<Interval>() + IVector::Constant(6, Interval(-r, r));
        NonlinearOptions o;
        o.method = method;
        const auto start = std::chrono::steady_clock::now();
        const ZeroProof z = verify_zero_in(g, X, o);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (z.unique()) return {r, z.iterations, s};
    }
    return {};
}

#line 1840 "lit/closedloop.nw"
int main() {
    verimob::book::BookValues values("spatial_four_bar");
    const SpatialFourBarParams p;
    
// <<Write Table 7 for the spatial four-bar>>
#line 1890 "lit/closedloop.nw"
const Interval beta("0.5"), beta_d(1.0), beta_d_range("[0.99, 1.01]");
const Table7 point = table7(p, beta, beta_d), range = table7(p, beta, beta_d_range);
const TMoMechanicalSystem<double> Sd = spatial_four_bar<double>(p);
double lo = 1e300, hi = -1e300;
for (int k = 0; k <= 200; ++k) {
    Eigen::VectorXd q(1), qd(1);
    q << mid(beta); qd << 0.99 + 0.02 * k / 200.0;
    const double F = Sd.generalized_forces(q, qd, 0.0)(0);
    lo = std::min(lo, F); hi = std::max(hi, F);
}
// <<Enclose F over the velocity interval by its quadratic form>>
#line 1883 "lit/closedloop.nw"
const Interval F0 = table7(p, beta, Interval(0.0)).F;
const Interval quadratic = F0 + (point.F - F0) * sqr(beta_d_range);
require_invariant(quadratic.lower() <= lo && hi <= quadratic.upper(), "examples/spatial_four_bar",
                  "the quadratic form encloses the sampled forces");
#line 1901 "lit/closedloop.nw"
std::ofstream t7("table7.tex");
char row[512];
t7 << "the paper, points & [1.03043] & [$-$0.05104] \\\\\n"
      "the paper, $\\dot\\beta\\pm1\\%$ & [1.03043] & [$-$0.26551, 0.16208] \\\\\n\\midrule\n";
std::snprintf(row, sizeof row, "Verimob, points & $%s$ & $%s$ \\\\\n", outward_fixed(point.M, 5).c_str(),
              outward_fixed(point.F, 5).c_str());
t7 << row;
std::snprintf(row, sizeof row, "Verimob, $\\dot\\beta\\pm1\\%%$, through the elements & $%s$ & $%s$ \\\\\n",
              outward_fixed(range.M, 5).c_str(), outward_fixed(range.F, 5).c_str());
t7 << row;
std::snprintf(row, sizeof row, "Verimob, $\\dot\\beta\\pm1\\%%$, quadratic form in $\\dot\\beta$ & -- & $%s$ \\\\\n",
              outward_fixed(quadratic, 5).c_str());
t7 << row;
std::snprintf(row, sizeof row, "sampled range, $\\dot\\beta\\pm1\\%%$ & -- & $[%.5f, %.5f]$ \\\\\n", lo, hi);
t7 << row;
values.number("M-width", width(point.M), "%.1e");
values.number("F-width", width(point.F), "%.1e");
values.number("F-range-width", width(range.F), "%.2e");
values.number("F-true-width", hi - lo, "%.2e");
values.number("F-overestimation", width(range.F) / (hi - lo), "%.2f");
values.text("F-sign", range.F.upper() < 0.0 ? "negative" : range.F.lower() > 0.0 ? "positive" : "undecided");
values.number("F-quadratic-width", width(quadratic), "%.2e");
values.number("F-quadratic-overestimation", width(quadratic) / (hi - lo), "%.3f");
values.number("seconds", point.seconds * 1e3, "%.1f");
std::printf("Table 7: M = [%.17g, %.17g], F = [%.17g, %.17g] (%.1f ms)\n", point.M.lower(), point.M.upper(),
            point.F.lower(), point.F.upper(), point.seconds * 1e3);
std::printf("  beta' +- 1%%: M = [%.8f, %.8f], F = [%.8f, %.8f]; sampled range of F [%.8f, %.8f]\n", range.M.lower(),
            range.M.upper(), range.F.lower(), range.F.upper(), lo, hi);
#line 1844 "lit/closedloop.nw"
    
// <<Write the Jacobian comparison and the search radii>>
#line 2002 "lit/closedloop.nw"
const Jacobians J = jacobians(p);
double w_el = 0.0, w_ad = 0.0, differ = 0.0;
for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
        w_el = std::max(w_el, width(J.elements(i, j)));
        w_ad = std::max(w_ad, width(J.ad(i, j)));
        differ = std::max(differ, std::abs(mid(J.elements(i, j)) - mid(J.ad(i, j))));
    }
values.number("jacobian-elements-width", w_el, "%.1e");
values.number("jacobian-ad-width", w_ad, "%.1e");
values.number("jacobian-midpoint-difference", differ, "%.1e");
std::ofstream jt("jacobian.tex");
for (int i = 0; i < 3; ++i) {
    const auto r = [&](int j) { const double x = mid(J.ad(i, j)); return std::abs(x) < 0.05 ? 0.0 : x; };
    std::snprintf(row, sizeof row, "%.1f & %.1f & %.1f \\\\\n", r(0), r(1), r(2));
    jt << row;
}
std::printf("constraint Jacobian: widest entry %.2e (elements), %.2e (AD); midpoints differ by %.2e\n", w_el, w_ad, differ);
const SpatialFourBarClosure g{p};
std::ofstream rt("radius.tex");
for (const auto method : {NonlinearMethod::Krawczyk, NonlinearMethod::NewtonGaussSeidel}) {
    const Radius R = widest_proved(g, mid(J.closure), method);
    const std::string key = method == NonlinearMethod::Krawczyk ? "krawczyk" : "ngs";
    values.number(key + "-radius", R.r, "%.3g");
    std::snprintf(row, sizeof row, "%s & %.3g & %d & %.1f \\\\\n", to_string(method), R.r, R.iterations, R.seconds * 1e3);
    rt << row;
    std::printf("%s: widest search box radius %.3g (%d iterations, %.1f ms)\n", to_string(method), R.r, R.iterations,
                R.seconds * 1e3);
}
#line 1845 "lit/closedloop.nw"
}
