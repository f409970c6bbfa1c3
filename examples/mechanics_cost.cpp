// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 4222 "lit/mechanics.nw"
// The cost and the overestimation of the double pendulum through transmission elements (lit/mechanics.nw).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include "verimob/ad.hpp"
#include "verimob/models/double_pendulum.hpp"
#include "support/book_values.hpp"
using namespace verimob;

namespace {
// <<Take the closed form with the factored determinant as the explicit formula>>
#line 4096 "lit/mechanics.nw"
using ExplicitFormula = DoublePendulumFormula;                  // factored determinant
template <class U> VectorX<U> explicit_rhs(const VectorX<U>& x) { return ExplicitFormula{}(x, U(0.0)); }
// <<Time a callable>>
#line 4101 "lit/mechanics.nw"
template <class Fn> double nanoseconds_per_call(Fn fn, int repeats) {
    fn();                                                // warm-up (builds cached models)
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) fn();
    const auto stop = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::nano>(stop - start).count() / repeats;
}
volatile double sink = 0.0;
#line 4236 "lit/mechanics.nw"
}  // namespace

int main() {
    const ModelFamily<DoublePendulum, DoublePendulumParams> family({}, Evaluation::untraced);
    const Eigen::VectorXd x = paper_nominal_state();
    
// <<Time one evaluation of f in each arithmetic>>
#line 4112 "lit/mechanics.nw"
const IVector xi = x.cast<Interval>();
const double t_el_d = nanoseconds_per_call([&] { sink = family(x, 0.0)(2); }, 200000);
const double t_ex_d = nanoseconds_per_call([&] { sink = explicit_rhs<double>(x)(2); }, 200000);
const double t_el_i = nanoseconds_per_call([&] { sink = family(xi, Interval(0.0))(2).lower(); }, 5000);

const double t_ex_i = nanoseconds_per_call([&] { sink = explicit_rhs<Interval>(xi)(2).lower(); }, 5000);
std::printf("one evaluation of f(x), double pendulum     elements     formula   ratio\n");
std::printf("  double                                 %9.0f ns %9.0f ns %7.1f\n", t_el_d, t_ex_d, t_el_d / t_ex_d);
std::printf("  Interval                               %9.0f ns %9.0f ns %7.1f\n", t_el_i, t_ex_i, t_el_i / t_ex_i);
#line 4242 "lit/mechanics.nw"
    
// <<Time the Taylor coefficients to order 20>>
#line 4131 "lit/mechanics.nw"
const ExplicitFormula formula;
const double t_el_t = nanoseconds_per_call([&] { sink = taylor_coefficients(family, xi, Interval(0.0), 20)[20](0).lower(); }, 200);
const double t_ex_t = nanoseconds_per_call([&] { sink = taylor_coefficients(formula, xi, Interval(0.0), 20)[20](0).lower(); }, 200);
OdeTaylorExpander<Interval, ModelFamily<DoublePendulum, DoublePendulumParams>> e_el(family, xi, Interval(0.0), 20);
OdeTaylorExpander<Interval, ExplicitFormula> e_ex(formula, xi, Interval(0.0), 20);
const double t_el_r = nanoseconds_per_call([&] { sink = e_el.expand(xi, Interval(0.0))[20](0).lower(); }, 200);
const double t_ex_r = nanoseconds_per_call([&] { sink = e_ex.expand(xi, Interval(0.0))[20](0).lower(); }, 200);
std::printf("  T<Interval>, order 20, record + expand %9.0f ns %9.0f ns %7.1f\n", t_el_t, t_ex_t, t_el_t / t_ex_t);
std::printf("  T<Interval>, order 20, re-expand       %9.0f ns %9.0f ns %7.1f\n", t_el_r, t_ex_r, t_el_r / t_ex_r);
std::printf("  tape nodes recorded                    %9d    %9d    %7.1f\n", e_el.tape_size(), e_ex.tape_size(),
            double(e_el.tape_size()) / e_ex.tape_size());
#line 4243 "lit/mechanics.nw"
    
// <<Measure the widths of q'' over a box>>
#line 4145 "lit/mechanics.nw"
IVector box(4);
for (int i = 0; i < 4; ++i) box(i) = Interval(x(i) - 1e-3, x(i) + 1e-3);
const IVector f_el = family(box, Interval(0.0)), f_ex = explicit_rhs<Interval>(box);
const IVector f_mv = mean_value_enclosure(family, box, Interval(0.0));
double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
for (int a = 0; a < 81; ++a) {
    Eigen::VectorXd p(4);
    for (int i = 0, c = a; i < 4; ++i, c /= 3) p(i) = x(i) + 1e-3 * (c % 3 - 1);
    const Eigen::VectorXd fp = explicit_rhs<double>(p);
    for (int k = 0; k < 2; ++k) { lo[k] = std::min(lo[k], fp(2 + k)); hi[k] = std::max(hi[k], fp(2 + k)); }
}
std::printf("widths of q'' over the box x0 +- 1e-3    elements     formula   sampled  (el/sampled, formula/sampled)\n");
for (int k = 0; k < 2; ++k) {
    const double w_el = width(f_el(2 + k)), w_ex = width(f_ex(2 + k)), w_s = hi[k] - lo[k];
    std::printf("  psi%ddd                                 %9.3e   %9.3e %9.3e  (%.2f, %.2f)\n", k + 1, w_el, w_ex, w_s,
                w_el / w_s, w_ex / w_s);
}
for (int k = 0; k < 2; ++k)
    std::printf("  psi%ddd, elements, mean-value form      %9.3e   (%.2f of sampled)\n", k + 1, width(f_mv(2 + k)),
                width(f_mv(2 + k)) / (hi[k] - lo[k]));
#line 4244 "lit/mechanics.nw"
    
// <<Measure the widths of q'' for an uncertain mass>>
#line 4173 "lit/mechanics.nw"
DoublePendulumParams uncertain;
uncertain.m1 = Interval("[0.99, 1.01]");
const ModelFamily<DoublePendulum, DoublePendulumParams> family_m(uncertain, Evaluation::untraced);
const IVector g_el = family_m(xi, Interval(0.0)), g_ex = ExplicitFormula{uncertain, DeterminantForm::Factored}(xi, Interval(0.0));
double mlo[2] = {HUGE_VAL, HUGE_VAL}, mhi[2] = {-HUGE_VAL, -HUGE_VAL};
for (int a = 0; a <= 20; ++a) {
    DoublePendulumParams pa;
    pa.m1 = Interval(0.99 + 0.001 * a);
    const Eigen::VectorXd fp = ExplicitFormula{pa, DeterminantForm::Factored}(x, 0.0);
    for (int k = 0; k < 2; ++k) { mlo[k] = std::min(mlo[k], fp(2 + k)); mhi[k] = std::max(mhi[k], fp(2 + k)); }
}
std::printf("widths of q'' at x0 for m1 in [0.99, 1.01] elements     formula   sampled  (el/sampled, formula/sampled)\n");
for (int k = 0; k < 2; ++k) {
    const double w_el = width(g_el(2 + k)), w_ex = width(g_ex(2 + k)), w_s = mhi[k] - mlo[k];
    std::printf("  psi%ddd                                 %9.3e   %9.3e %9.3e  (%.2f, %.2f)\n", k + 1, w_el, w_ex, w_s,
                w_el / w_s, w_ex / w_s);
}
#line 4245 "lit/mechanics.nw"
    
// <<Find the box radius at which the linear solve breaks down>>
#line 4205 "lit/mechanics.nw"
double radius = 1e-3, last_ok = 0.0;
for (; radius < 4.0; radius *= 2.0) {
    IVector b(4);
    for (int i = 0; i < 4; ++i) b(i) = Interval(x(i) - radius, x(i) + radius);
    try { (void)family(b, Interval(0.0)); last_ok = radius; } catch (const MechanicsError&) { break; }
}
std::printf("largest box radius (doubling from 1e-3) with certainly positive pivots: %.3g (fails at %.3g)\n",
            last_ok, radius);
#line 4246 "lit/mechanics.nw"
    verimob::book::BookValues v("mechanics_cost");
    
// <<Write the costs of one evaluation for the book>>
#line 4257 "lit/mechanics.nw"
v.number("double-el", t_el_d * 1e-3, "%.2g");   v.number("double-ex", t_ex_d * 1e-3, "%.2g");
v.number("double-ratio", t_el_d / t_ex_d, "%.2g");
v.number("interval-el", t_el_i * 1e-3, "%.2g"); v.number("interval-ex", t_ex_i * 1e-3, "%.2g");
v.number("interval-ratio", t_el_i / t_ex_i, "%.2g");
v.number("taylor-el", t_el_t * 1e-6, "%.2g");   v.number("taylor-ex", t_ex_t * 1e-6, "%.2g");
v.number("taylor-ratio", t_el_t / t_ex_t, "%.2g");
v.number("nodes-el", e_el.tape_size(), "%.0f"); v.number("nodes-ex", e_ex.tape_size(), "%.0f");
v.number("nodes-ratio", double(e_el.tape_size()) / e_ex.tape_size(), "%.2g");
#line 4248 "lit/mechanics.nw"
    
// <<Write the widths of q'' and their overestimation for the book>>
#line 4272 "lit/mechanics.nw"
for (int k = 0; k < 2; ++k) {
    const std::string c = std::to_string(k + 1);
    const double w_s = hi[k] - lo[k], m_s = mhi[k] - mlo[k];
    v.number("box-el-" + c, width(f_el(2 + k)));  v.number("box-ex-" + c, width(f_ex(2 + k)));
    v.number("box-mv-" + c, width(f_mv(2 + k)));  v.number("box-sampled-" + c, w_s);
    v.number("box-el-over-" + c, width(f_el(2 + k)) / w_s, "%.2g");
    v.number("box-ex-over-" + c, width(f_ex(2 + k)) / w_s, "%.2g");
    v.number("box-mv-over-" + c, width(f_mv(2 + k)) / w_s, "%.3g");
    v.number("mass-el-" + c, width(g_el(2 + k)));  v.number("mass-ex-" + c, width(g_ex(2 + k)));
    v.number("mass-sampled-" + c, m_s);
    v.number("mass-el-over-" + c, width(g_el(2 + k)) / m_s, "%.2g");
    v.number("mass-ex-over-" + c, width(g_ex(2 + k)) / m_s, "%.2g");
}
#line 4249 "lit/mechanics.nw"
    
// <<Write the box radius at which the linear solve breaks down for the book>>
#line 4291 "lit/mechanics.nw"
char phrase[128];
if (radius < 4.0)
    std::snprintf(phrase, sizeof phrase, "for box radii between %.2g and %.2g", last_ok, radius);
else
    std::snprintf(phrase, sizeof phrase, "for no box radius up to %.2g", last_ok);
v.text("breakdown", phrase);
#line 4250 "lit/mechanics.nw"
}
