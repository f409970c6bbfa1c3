// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 2368 "lit/mechanics.nw"
// The analogue of the paper's Table 3: a length through transmission elements, intervals vs Taylor models.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <utility>
#include <vector>
#include "verimob/models/double_pendulum.hpp"
#include "verimob/taylor_model.hpp"
#include "support/book_values.hpp"
using namespace verimob;

namespace {
// <<Compute the tip distance through the map chain>>
#line 2399 "lit/mechanics.nw"
template <class T> T tip_distance(const T& L1, const T& L2, const T& p1, const T& p2) {
    const TMoMechanicalSystem<T> S = double_pendulum_chain(T(1.0), T(1.0), L1, L2, T(9.81));
    VectorX<T> qv(2), zero(2);
    qv << p1, p2;
    zero << T(0.0), T(0.0);
    const Workspace<T> ws = S.kinematics(qv, zero, zero);
    const Vector3<T> r = ws[S.frame_named("K4")].r;
    return sqrt(r(0) * r(0) + r(1) * r(1) + r(2) * r(2));
}
// <<Compare the widths of the three range bounders>>
#line 2528 "lit/mechanics.nw"
void bounder_row(const char* model, const TaylorModel& tm, double sampled, std::ofstream& out) {
    const double w[3] = {width(bound_naive(tm)), width(bound_ldb(tm)), width(bound_qfb(tm))};
    char line[512];
    std::snprintf(line, sizeof line, "%s & %.4g & %.4g & %.4g & %.4g \\\\\n", model, sampled, w[0], w[1], w[2]);
    std::printf("bounders: %s", line);
    out << line;
}
// <<Enclose the tip distance in every arithmetic for one uncertainty>>
#line 2417 "lit/mechanics.nw"
void row(const char* u_text, std::ofstream& tex, std::ofstream& bounders, verimob::book::BookValues& values) {
    const Interval u(u_text), band = Interval(1.0) + Interval(-u.upper(), u.upper());
    const Interval pi = pi_interval();
    const Interval L = 1000.0 * band, P1 = 3.0 * pi / 4.0 * band, P2 = -11.0 * pi / 20.0 * band;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    const int k = 10;
    for (int a = 0; a <= k; ++a) for (int b = 0; b <= k; ++b) for (int c = 0; c <= k; ++c) for (int d = 0; d <= k; ++d) {
        auto at = [&](const Interval& x, int i) { return x.lower() + (x.upper() - x.lower()) * i / k; };
        const double v = tip_distance(at(L, a), at(L, b), at(P1, c), at(P2, d));
        lo = std::min(lo, v); hi = std::max(hi, v);
    }
    const Interval iv = tip_distance(L, L, P1, P2);
    const int n = 8, m = 4;
    const TaylorModel tm = tip_distance(TaylorModel::variable(n, m, 0, L), TaylorModel::variable(n, m, 1, L),
                                        TaylorModel::variable(n, m, 2, P1), TaylorModel::variable(n, m, 3, P2));
    const Interval naive = bound_naive(tm), ldb = bound_ldb(tm), qfb = bound_qfb(tm);
    std::printf("+-%-5.0f%% [%9.3f, %9.3f]  %24s %24s %24s %24s\n", 100.0 * mid(u), lo, hi, to_string(iv, 7).c_str(),
                to_string(naive, 7).c_str(), to_string(ldb, 7).c_str(), to_string(qfb, 7).c_str());
    char line[512];
    auto down1 = [](double x) { return std::floor(10.0 * x) / 10.0; };      // outward to 0.1 mm
    auto up1 = [](double x) { return std::ceil(10.0 * x) / 10.0; };
    std::snprintf(line, sizeof line, "$\\pm%.0f\\%%$ & [%.1f, %.1f] & [%.1f, %.1f] & [%.1f, %.1f] & [%.1f, %.1f] & [%.1f, %.1f] \\\\\n",
                  100.0 * mid(u), lo, hi, down1(iv.lower()), up1(iv.upper()), down1(naive.lower()),
                  up1(naive.upper()), down1(ldb.lower()), up1(ldb.upper()), down1(qfb.lower()), up1(qfb.upper()));
    tex << line;
    std::snprintf(line, sizeof line, "tip distance, $\\pm%.0f\\%%$ & 4 & 8", 100.0 * mid(u));
    bounder_row(line, tm, hi - lo, bounders);
    
// <<Write the widths of the tip distance for the book>>
#line 2455 "lit/mechanics.nw"
const std::string pct = std::to_string(static_cast<int>(std::lround(100.0 * mid(u))));
values.number(pct + "-sampled", hi - lo, "%.0f");
values.number(pct + "-interval", width(iv), "%.0f");
values.number(pct + "-interval-ratio", width(iv) / (hi - lo), "%.2g");
const double excess = 100.0 * (width(ldb) / (hi - lo) - 1.0);
char phrase[96];
if (excess < 0.01) std::snprintf(phrase, sizeof phrase, "agrees with the sampled width to four digits");
else std::snprintf(phrase, sizeof phrase, "exceeds the sampled width by %.2g~%%", excess);
values.text(pct + "-ldb", phrase);
values.number(pct + "-naive-excess", 100.0 * (width(naive) / (hi - lo) - 1.0), "%.2g");
#line 2445 "lit/mechanics.nw"
}
// <<Bound random polynomials with each range bounder>>
#line 2538 "lit/mechanics.nw"
TaylorModel random_polynomial(std::mt19937_64& rng, int order, int vars, bool convex, double radius) {
    const TaylorSpace& s = TaylorSpace::get(order, vars);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> c(s.size(), 0.0);
    for (std::size_t k = 1; k < c.size(); ++k) {
        c[k] = u(rng) * std::ldexp(1.0, -s.degree(k));
        if (convex && s.degree(k) == 1) c[k] *= 0.2;
        if (convex && s.degree(k) == 2 && s.all_even(k)) c[k] += 0.75;      // the squares x_i^2
        c[k] = std::ldexp(c[k], s.degree(k) * std::ilogb(radius));           // P(radius x), exactly
    }
    return TaylorModel::polynomial(order, vars, c);
}
// <<Sample the width of a polynomial on a grid>>
#line 2569 "lit/mechanics.nw"
double sampled_width(const TaylorModel& t) {
    const TaylorSpace& s = t.space();
    const int m = s.vars(), k = 40;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    std::vector<double> x(static_cast<std::size_t>(m));
    for (long g = 0; g < std::lround(std::pow(k + 1, m)); ++g) {
        long r = g;
        for (double& xi : x) { xi = -1.0 + 2.0 * static_cast<double>(r % (k + 1)) / k; r /= k + 1; }
        double v = 0.0;
        for (std::size_t j = 0; j < s.size(); ++j) {
            double term = t.coefficients()[j];
            for (int i = 0; i < m; ++i) term *= std::pow(x[static_cast<std::size_t>(i)], s.exponent(j, i));
            v += term;
        }
        lo = std::min(lo, v); hi = std::max(hi, v);
    }
    return hi - lo;
}
#line 2551 "lit/mechanics.nw"
void random_rows(std::ofstream& out) {
    bounder_row("$x_1^2+x_2^2-0.1x_1$ & 2 & 2", TaylorModel::polynomial(2, 2, {0.0, -0.1, 0.0, 1.0, 0.0, 1.0}),
                2.1 + 0.0025, out);
    std::mt19937_64 rng(2026);
    char name[128];
    for (int kind = 0; kind <= 2; ++kind)                       // general, convex, convex on a quarter box
        for (const auto& [order, vars] : {std::pair{6, 3}, std::pair{10, 2}})
            for (int draw = 0; draw < 2; ++draw) {
                const TaylorModel t = random_polynomial(rng, order, vars, kind > 0, kind == 2 ? 0.25 : 1.0);
                std::snprintf(name, sizeof name, "%s & %d & %d",
                              kind == 0 ? "general" : kind == 1 ? "convex-dominated" : "convex-dom., radius $1/4$",
                              vars, order);
                bounder_row(name, t, sampled_width(t), out);
            }
}
#line 2386 "lit/mechanics.nw"
}  // namespace

int main() {
    std::ofstream tex("table.tex"), bounders("bounders.tex");
    verimob::book::BookValues values("kinematics_tm");
    std::printf("%-8s %24s %24s %24s %24s %24s\n", "uncert.", "sampled [mm]", "intervals [mm]",
                "Taylor, naive [mm]", "Taylor, LDB [mm]", "Taylor, QFB [mm]");
    for (const char* u : {"0.01", "0.1"}) row(u, tex, bounders, values);
    random_rows(bounders);
}
