// Tangled from lit/trace.nw by notangle; do not edit: edit lit/trace.nw and run make tangle.
#line 1884 "lit/trace.nw"
// The double pendulum as hand formula, element model and trace, and chains of n links: costs (lit/trace.nw).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>
#include "verimob/lohner.hpp"
#include "verimob/models/double_pendulum.hpp"
#include "verimob/tm_ivp.hpp"
#include "verimob/trace.hpp"
#include "support/book_values.hpp"
using namespace verimob;

namespace {
volatile double sink = 0.0;
// <<Time a callable, best of five>>
#line 1938 "lit/trace.nw"
template <class Fn> double nanoseconds_per_call(Fn fn, int repeats) {
    fn();                                                // warm-up (builds cached models)
    double best = HUGE_VAL;
    for (int round = 0; round < 5; ++round) {
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < repeats; ++i) fn();
        const auto stop = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::nano>(stop - start).count() / repeats);
    }
    return best;
}
// <<Run Lohner's method on one form of the pendulum>>
#line 1982 "lit/trace.nw"
struct LohnerRow { double breakdown, cpu; std::size_t steps; };
template <class Fn> LohnerRow lohner_row(const Fn& f) {
    const LohnerIntegrator<Fn> solver(f, LohnerOptions{});
    const IvpResult full = solver.integrate(paper_initial_box(), 0.0, 2.0, double_pendulum_state_names());
    double cpu = HUGE_VAL;
    for (int k = 0; k < 3; ++k)
        cpu = std::min(cpu, solver.integrate(paper_initial_box(), 0.0, 0.4, double_pendulum_state_names()).cpu_seconds);
    return {full.t_reached, cpu, full.steps.size()};
}
// <<Build a planar chain of n links>>
#line 2124 "lit/trace.nw"
struct ChainParams { int links = 2; };
template <class t> TMoMechanicalSystem<t> planar_chain(int n) {
    std::vector<TMoFrame<t>> K(static_cast<std::size_t>(2 * n + 1));
    std::vector<TMoAngularVariable<t>> psi(static_cast<std::size_t>(n));
    TMoMapChain<t> chain;
    TMoVariableList<t> q;
    const t one = param_cast<t>(Interval(1.0));
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        const TMoVector<t> rod(t(0.0), t(0.0), -one);
        chain << TMoElementaryJoint<t>(K[2 * i], K[2 * i + 1], psi[i], xAxis)
              << TMoRigidLink<t>(K[2 * i + 1], K[2 * i + 2], rod) << TMoMassElement<t>(K[2 * i + 2], one);
        psi[i].named("psi" + std::to_string(i + 1));
        q << psi[i];
    }
    return TMoMechanicalSystem<t>(q, chain, K[0], zAxis, param_cast<t>(Interval("9.81")));
}
template <class t> struct PlanarChain {
    explicit PlanarChain(const ChainParams& p) : system(planar_chain<t>(p.links)) {}
    const TMoMechanicalSystem<t> system;
};
// <<Build a spatial chain of n links>>
#line 2150 "lit/trace.nw"
template <class t> TMoMechanicalSystem<t> spatial_chain(int n) {
    std::vector<TMoFrame<t>> K(static_cast<std::size_t>(2 * n + 1));
    std::vector<TMoAngularVariable<t>> psi(static_cast<std::size_t>(n));
    TMoMapChain<t> chain;
    TMoVariableList<t> q;
    const t one = param_cast<t>(Interval(1.0));
    const TMoVector<t> rod(param_cast<t>(Interval("0.6")), t(0.0), -param_cast<t>(Interval("0.8")));
    const Axis axes[] = {xAxis, yAxis, zAxis};
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        chain << TMoElementaryJoint<t>(K[2 * i], K[2 * i + 1], psi[i], axes[i % 3])
              << TMoRigidLink<t>(K[2 * i + 1], K[2 * i + 2], rod) << TMoMassElement<t>(K[2 * i + 2], one);
        psi[i].named("psi" + std::to_string(i + 1));
        q << psi[i];
    }
    return TMoMechanicalSystem<t>(q, chain, K[0], zAxis, param_cast<t>(Interval("9.81")));
}
template <class t> struct SpatialChain {
    explicit SpatialChain(const ChainParams& p) : system(spatial_chain<t>(p.links)) {}
    const TMoMechanicalSystem<t> system;
};
// <<Describe one chain of n links as measured>>
#line 2195 "lit/trace.nw"
constexpr double not_measured = NAN;          // a column that this run did not measure
struct ChainRow {
    int n = 0, nodes = 0;
    double el_d = not_measured, tr_d = not_measured, solve_d = not_measured;   // nanoseconds
    double el_i = not_measured, tr_i = not_measured, solve_i = not_measured;
    double el_tf = not_measured, tr_tf = not_measured, lohner = not_measured, tm = not_measured;
    double tm_steps = not_measured;               // steps the Taylor-model run took to t = h
};
bool tm_at(int n) { return n <= 8; }             // the Taylor-model step, also with --full
Eigen::VectorXd chain_state(int n) {
    Eigen::VectorXd x(2 * n);
    for (int i = 0; i < 2 * n; ++i) x(i) = 0.1 * (i + 1);
    return x;
}
// <<Time a costly callable, best of three>>
#line 2216 "lit/trace.nw"
template <class Fn> double nanoseconds_per_costly_call(Fn fn) {
    const auto first_start = std::chrono::steady_clock::now();
    fn();
    const double first = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - first_start).count();
    const int repeats = std::max(1, static_cast<int>(5e7 / first));
    double best = HUGE_VAL;
    for (int round = 0; round < 3; ++round) {
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < repeats; ++i) fn();
        const auto stop = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::nano>(stop - start).count() / repeats);
    }
    return best;
}
// <<Time one verified step, best of three>>
#line 2237 "lit/trace.nw"
template <class Run> std::pair<double, double> nanoseconds_per_step(const Run& run, const std::string& what) {
    double best = HUGE_VAL, steps = 0;
    for (int round = 0; round < 3; ++round) {
        const IvpResult r = run();
        if (r.status != IvpStatus::Completed || r.steps.empty()) {
            std::printf("  %s: %s (%s): no cost recorded\n", what.c_str(), to_string(r.status), r.message.c_str());
            return {not_measured, not_measured};
        }
        steps = static_cast<double>(r.steps.size());
        if (round == 0 && r.steps.size() != 1) std::printf("  %s: %zu steps\n", what.c_str(), r.steps.size());
        best = std::min(best, 1e9 * r.cpu_seconds / steps);
        if (r.cpu_seconds > 0.5) break;                  // one run of a costly step suffices
    }
    return {best, steps};
}
// <<Time a chain of n links in every arithmetic>>
#line 2255 "lit/trace.nw"
template <template <class> class Chain>
ChainRow time_chain(const char* kind, int n, bool verified) {
    const ChainParams p{n};
    const ModelFamily<Chain, ChainParams> elements(p, Evaluation::untraced);
    const Eigen::VectorXd x = chain_state(n);
    const Trace trace = trace_model<Chain>(p, x);
    const IVector xi = x.cast<Interval>();
    ChainRow r;
    r.n = n;
    r.nodes = trace.size();
    
// <<Time f and the solve alone in double and Interval>>
#line 2275 "lit/trace.nw"
const int reps = std::max(20, 20000 / (n * n));
r.el_d = nanoseconds_per_call([&] { sink = elements(x, 0.0)(n); }, reps);
r.tr_d = nanoseconds_per_call([&] { sink = trace(x, 0.0)(n); }, reps);
r.el_i = nanoseconds_per_call([&] { sink = elements(xi, Interval(0.0))(n).lower(); }, reps / 10 + 1);
r.tr_i = nanoseconds_per_call([&] { sink = trace(xi, Interval(0.0))(n).lower(); }, reps / 10 + 1);
const Eigen::MatrixXd M = elements.mass_matrix(Eigen::VectorXd(x.head(n)));
const IMatrix Mi = elements.mass_matrix(IVector(xi.head(n)));
const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
const IVector bi = b.cast<Interval>();
r.solve_d = nanoseconds_per_call([&] { sink = solve_symmetric(M, b, "trace_cost")(0); }, reps);
r.solve_i = nanoseconds_per_call([&] { sink = solve_symmetric(Mi, bi, "trace_cost")(0).lower(); }, reps / 10 + 1);
#line 2266 "lit/trace.nw"
    if (verified) {
        
// <<Time the Taylor coefficients to order 20 with their Jacobians>>
#line 2289 "lit/trace.nw"
r.el_tf = nanoseconds_per_costly_call(
    [&] { sink = taylor_coefficient_jacobians(elements, xi, Interval(0.0), 20).coeff[20](n).lower(); });
r.tr_tf = nanoseconds_per_costly_call(
    [&] { sink = taylor_coefficient_jacobians(trace, xi, Interval(0.0), 20).coeff[20](n).lower(); });
#line 2268 "lit/trace.nw"
        
// <<Time one Lohner step and one Taylor-model step on the trace>>
#line 2296 "lit/trace.nw"
const double h = 1e-6;
IVector box(2 * n), one_angle = xi;                // every component uncertain; only the first angle
for (int i = 0; i < 2 * n; ++i) box(i) = Interval(x(i) - 1e-8, x(i) + 1e-8);
one_angle(0) = Interval(x(0) - 1e-4, x(0) + 1e-4);
LohnerOptions lo;
lo.h_max = h;
TaylorModelIvpOptions to;
to.h_max = h;
to.h_min = h / 4;
const LohnerIntegrator<Trace> lohner(trace, lo);
const TaylorModelIntegrator<Trace> taylor(trace, to);
const std::string where = std::string(kind) + " chain, n = " + std::to_string(n);
r.lohner = nanoseconds_per_step([&] { return lohner.integrate(box, 0.0, h); }, "Lohner, " + where).first;
if (tm_at(n))
    std::tie(r.tm, r.tm_steps) =
        nanoseconds_per_step([&] { return taylor.integrate(one_angle, 0.0, h); }, "Taylor models, " + where);
#line 2269 "lit/trace.nw"
    }
    return r;
}
// <<Fit the exponent of a cost in n>>
#line 2319 "lit/trace.nw"
double fitted_exponent(const std::vector<ChainRow>& rows, double ChainRow::*cost) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (const ChainRow& r : rows)
        if (r.n >= 4 && std::isfinite(r.*cost)) {
            const double lx = std::log(double(r.n)), ly = std::log(r.*cost);
            sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly; ++m;
        }
    if (m < 2) return not_measured;
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}
// <<Name the columns of the chain tables>>
#line 2337 "lit/trace.nw"
struct ChainColumn { const char* key; double ChainRow::*cost; double ns_per_unit; };
constexpr ChainColumn eval_columns[] = {
    {"elements-double", &ChainRow::el_d, 1e3}, {"trace-double", &ChainRow::tr_d, 1e3},
    {"solve-double", &ChainRow::solve_d, 1e3}, {"elements-interval", &ChainRow::el_i, 1e3},
    {"trace-interval", &ChainRow::tr_i, 1e3}, {"solve-interval", &ChainRow::solve_i, 1e3}};
constexpr ChainColumn verified_columns[] = {
    {"elements-tf", &ChainRow::el_tf, 1e6}, {"trace-tf", &ChainRow::tr_tf, 1e6},
    {"lohner", &ChainRow::lohner, 1e6}, {"tm", &ChainRow::tm, 1e6}};
std::string table_cell(double v, const char* format = "%.3g") {
    if (!std::isfinite(v)) return "--";
    char buf[32];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}
// <<Write one block of a chain table>>
#line 2357 "lit/trace.nw"
template <std::size_t N>
void write_chain_block(std::ostream& tex, const char* title, const std::vector<ChainRow>& rows,
                       const ChainColumn (&columns)[N], bool with_nodes) {
    tex << "\\midrule\n\\multicolumn{" << N + 1 + (with_nodes ? 1 : 0) << "}{l}{" << title << "} \\\\\n";
    for (const ChainRow& r : rows) {
        if (std::none_of(std::begin(columns), std::end(columns), [&](const ChainColumn& c) { return std::isfinite(r.*c.cost); }))
            continue;                                    // a size at which this table measured nothing
        tex << r.n;
        for (const ChainColumn& c : columns) tex << " & " << table_cell(r.*c.cost / c.ns_per_unit);
        if (with_nodes) tex << " & " << r.nodes;
        tex << " \\\\\n";
    }
    tex << "$k$, $n\\ge 4$";
    for (const ChainColumn& c : columns) tex << " & " << table_cell(fitted_exponent(rows, c.cost), "%.2f");
    if (with_nodes) tex << " & ";
    tex << " \\\\\n";
}
// <<Write the values of one chain for the book>>
#line 2382 "lit/trace.nw"
template <std::size_t N>
void write_chain_column_values(book::BookValues& v, const std::string& kind, const std::vector<ChainRow>& rows,
                               const ChainColumn (&columns)[N]) {
    for (const ChainColumn& c : columns) {
        const double k = fitted_exponent(rows, c.cost);
        std::printf(" %s %s", c.key, table_cell(k, "%.2f").c_str());
        v.text("chain-" + kind + "-exponent-" + c.key, table_cell(k, "%.2g"));
        for (const ChainRow& r : rows)
            if (std::isfinite(r.*c.cost))
                v.number("chain-" + kind + "-" + std::to_string(r.n) + "-" + c.key, r.*c.cost / c.ns_per_unit);
    }
}
void write_chain_values(book::BookValues& v, const std::string& kind, const std::vector<ChainRow>& rows) {
    std::printf("  %s chain:", kind.c_str());
    write_chain_column_values(v, kind, rows, eval_columns);
    write_chain_column_values(v, kind, rows, verified_columns);
    std::printf("\n");
    const ChainRow& last = rows.back();
    v.number("chain-" + kind + "-ratio", last.el_d / last.tr_d, "%.2g");
    v.number("chain-" + kind + "-solve-share-double", last.solve_d / last.tr_d, "%.2g");
    v.number("chain-" + kind + "-solve-share-interval", last.solve_i / last.tr_i, "%.2g");
}
#line 1916 "lit/trace.nw"
}  // namespace

int main(int argc, char** argv) {
    const bool full = argc > 1 && std::string(argv[1]) == "--full";
    const ModelFamily<DoublePendulum, DoublePendulumParams> elements({}, Evaluation::untraced);
    const DoublePendulumFormula formula;
    const Eigen::VectorXd x = paper_nominal_state();
    const auto record_start = std::chrono::steady_clock::now();
    const Trace trace = trace_model<DoublePendulum>(DoublePendulumParams{}, x);
    const double record_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - record_start).count();
    const Trace raw = trace_model<DoublePendulum>(DoublePendulumParams{}, x, 0.0, TraceOptions{false});
    const Trace plain = trace_model<DoublePendulum>(DoublePendulumParams{}, x, 0.0, TraceOptions{true, false});
    
// <<Time one evaluation of the three forms in each arithmetic>>
#line 1952 "lit/trace.nw"
const IVector xi = x.cast<Interval>();
struct Costs { double d, i, tf; };
const auto costs = [&](const auto& f) {
    Costs c;
    c.d = nanoseconds_per_call([&] { sink = f(x, 0.0)(2); }, 100000);
    c.i = nanoseconds_per_call([&] { sink = f(xi, Interval(0.0))(2).lower(); }, 5000);
    c.tf = nanoseconds_per_call(
        [&] { sink = taylor_coefficient_jacobians(f, xi, Interval(0.0), 20).coeff[20](0).lower(); }, 20);
    return c;
};
const Costs c_formula = costs(formula), c_elements = costs(elements), c_trace = costs(trace);
std::printf("one evaluation, double pendulum       formula    elements       trace  el/formula  trace/formula\n");
const auto row = [](const char* what, double f, double e, double t) {
    std::printf("  %-32s %9.3g %11.3g %11.3g %10.2f %13.2f\n", what, f, e, t, e / f, t / f);
};
row("double (us)", c_formula.d * 1e-3, c_elements.d * 1e-3, c_trace.d * 1e-3);
row("Interval (us)", c_formula.i * 1e-3, c_elements.i * 1e-3, c_trace.i * 1e-3);
row("T<F<Interval>>, order 20 (ms)", c_formula.tf * 1e-6, c_elements.tf * 1e-6, c_trace.tf * 1e-6);
std::printf("tape: %ld operations executed while recording, %d nodes recorded, %d after simplification "
            "(%d unsimplified), %d guards, %d constants, %d sin-cos pairs; recorded in %.2f ms\n",
            trace.statistics().operations, trace.statistics().recorded, trace.size(), raw.size(),
            trace.statistics().guards, trace.statistics().constants, trace.statistics().sin_cos_pairs, record_ms);
#line 1930 "lit/trace.nw"
    
// <<Run Lohner's method on the three forms>>
#line 1994 "lit/trace.nw"
const LohnerRow l_formula = lohner_row(formula), l_elements = lohner_row(elements), l_trace = lohner_row(trace);
const LohnerRow l_plain = lohner_row(plain);                 // the trace without its enclosure program
std::printf("Lohner, paper's box               formula    elements       trace\n");
std::printf("  break-down (s)               %10.3f  %10.3f  %10.3f\n", l_formula.breakdown, l_elements.breakdown,
            l_trace.breakdown);
std::printf("  CPU over [0, 0.4] (s)        %10.3g  %10.3g  %10.3g\n", l_formula.cpu, l_elements.cpu, l_trace.cpu);
std::printf("  the trace without the identity and Cramer's rule: break-down %.3f s, CPU %.3g s\n",
            l_plain.breakdown, l_plain.cpu);
#line 1931 "lit/trace.nw"
    
// <<Write the costs of the three forms for the book>>
#line 2005 "lit/trace.nw"
book::BookValues v("trace_cost");
const auto put = [&](const std::string& key, const Costs& c) {
    v.number(key + "-double-us", c.d * 1e-3, "%.2g");
    v.number(key + "-interval-us", c.i * 1e-3, "%.2g");
    v.number(key + "-tf-ms", c.tf * 1e-6, "%.2g");
};
put("formula", c_formula); put("elements", c_elements); put("trace", c_trace);
v.number("elements-double-ratio", c_elements.d / c_formula.d, "%.2g");
v.number("trace-double-ratio", c_trace.d / c_formula.d, "%.2g");
v.number("elements-tf-ratio", c_elements.tf / c_formula.tf, "%.2g");
v.number("trace-tf-ratio", c_trace.tf / c_formula.tf, "%.2g");
v.number("operations", double(trace.statistics().operations), "%.0f");
v.number("recorded", trace.statistics().recorded, "%.0f");
v.number("nodes", trace.size(), "%.0f");
v.number("raw-nodes", raw.size(), "%.0f");
v.number("guards", trace.statistics().guards, "%.0f");
v.number("pairs", trace.statistics().sin_cos_pairs, "%.0f");
v.number("record-ms", record_ms, "%.2g");
v.number("identities", trace.statistics().identities, "%.0f");
v.number("enclosure-nodes", trace.statistics().enclosure_nodes, "%.0f");
v.number("plain-breakdown", l_plain.breakdown, "%.3f");
v.number("plain-cpu-ms", 1000.0 * l_plain.cpu, "%.2g");
const std::pair<const char*, LohnerRow> lrows[] = {{"formula", l_formula}, {"elements", l_elements},
                                                   {"trace", l_trace}};
std::ofstream tex("table.tex");
for (const auto& [key, r] : lrows) {
    v.number(std::string(key) + "-breakdown", r.breakdown, "%.3f");
    v.number(std::string(key) + "-cpu-ms", 1000.0 * r.cpu, "%.2g");
}
char line[256];
std::snprintf(line, sizeof line, "one $f$ in \\texttt{double} ($\\mu$s) & %.2g & %.2g & %.2g & %.2g \\\\\n",
              c_formula.d * 1e-3, c_elements.d * 1e-3, c_trace.d * 1e-3, 1.3 * c_formula.d * 1e-3);
tex << line;
std::snprintf(line, sizeof line, "one $f$ in \\texttt{Interval} ($\\mu$s) & %.2g & %.2g & %.2g & -- \\\\\n",
              c_formula.i * 1e-3, c_elements.i * 1e-3, c_trace.i * 1e-3);
tex << line;
std::snprintf(line, sizeof line, "order 20 in \\texttt{T<F<Interval>{}>} (ms) & %.2g & %.2g & %.2g & %.2g \\\\\n",
              c_formula.tf * 1e-6, c_elements.tf * 1e-6, c_trace.tf * 1e-6, 1.3 * c_formula.tf * 1e-6);
tex << line;
std::snprintf(line, sizeof line, "Lohner break-down (s) & %.3f & %.3f & %.3f & $\\ge 0.611$ \\\\\n",
              l_formula.breakdown, l_elements.breakdown, l_trace.breakdown);
tex << line;
std::snprintf(line, sizeof line, "Lohner CPU over $[0, 0.4]$ (ms) & %.2g & %.2g & %.2g & $\\le 20$ \\\\\n",
              1000.0 * l_formula.cpu, 1000.0 * l_elements.cpu, 1000.0 * l_trace.cpu);
tex << line;
#line 1932 "lit/trace.nw"
    
// <<Measure the widths of q'' over a box in each form>>
#line 2058 "lit/trace.nw"
IVector box(4);
for (int i = 0; i < 4; ++i) box(i) = Interval(x(i) - 1e-3, x(i) + 1e-3);
const IVector w_el = elements(box, Interval(0.0)), w_pl = plain(box, Interval(0.0));
const IVector w_tr = trace(box, Interval(0.0)), w_fo = formula(box, Interval(0.0));
double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
for (int a = 0; a < 81; ++a) {
    Eigen::VectorXd p(4);
    for (int i = 0, c = a; i < 4; ++i, c /= 3) p(i) = x(i) + 1e-3 * (c % 3 - 1);
    const Eigen::VectorXd fp = formula(p, 0.0);
    for (int k = 0; k < 2; ++k) { lo[k] = std::min(lo[k], fp(2 + k)); hi[k] = std::max(hi[k], fp(2 + k)); }
}
std::printf("widths of q'' over x0 +- 1e-3 against the sampled range: elements, trace without identity, trace, formula\n");
for (int k = 0; k < 2; ++k) {
    const double ws = hi[k] - lo[k];
    const std::string c = std::to_string(k + 1);
    std::printf("  psi%ddd  %.3f  %.3f  %.3f  %.3f\n", k + 1, width(w_el(2 + k)) / ws, width(w_pl(2 + k)) / ws,
                width(w_tr(2 + k)) / ws, width(w_fo(2 + k)) / ws);
    v.number("box-elements-over-" + c, width(w_el(2 + k)) / ws, "%.2f");
    v.number("box-plain-over-" + c, width(w_pl(2 + k)) / ws, "%.2f");
    v.number("box-trace-over-" + c, width(w_tr(2 + k)) / ws, "%.2f");
    v.number("box-formula-over-" + c, width(w_fo(2 + k)) / ws, "%.2f");
}
#line 1933 "lit/trace.nw"
    
// <<Time the planar and spatial chains of n links>>
#line 2407 "lit/trace.nw"
std::vector<int> sizes = {2, 4, 8, 16};
if (full) { sizes.clear(); for (int n = 2; n <= 16; ++n) sizes.push_back(n); }
const auto verified_at = [&](int n) { return full || n <= 8; };
std::vector<ChainRow> planar, spatial;
std::printf("chain    n   one f (us): elements trace solve, Interval: elements trace solve; (ms) T<F<Interval>> "
            "order 20: elements trace; Lohner step, TM step; nodes\n");
const auto print_row = [](const char* kind, const ChainRow& r) {
    std::printf("  %-7s %2d", kind, r.n);
    for (const ChainColumn& c : eval_columns) std::printf(" %8s", table_cell(r.*c.cost / c.ns_per_unit).c_str());
    for (const ChainColumn& c : verified_columns) std::printf(" %8s", table_cell(r.*c.cost / c.ns_per_unit).c_str());
    std::printf(" %6d\n", r.nodes);
};
for (int n : sizes) { planar.push_back(time_chain<PlanarChain>("planar", n, verified_at(n))); print_row("planar", planar.back()); }
for (int n : sizes) { spatial.push_back(time_chain<SpatialChain>("spatial", n, verified_at(n))); print_row("spatial", spatial.back()); }
// <<Write the costs of the chains and their exponents for the book>>
#line 2425 "lit/trace.nw"
std::printf("fitted exponent k of the cost in n (n >= 4):\n");
write_chain_values(v, "planar", planar);
write_chain_values(v, "spatial", spatial);
v.number("chain-largest-n", planar.back().n, "%.0f");
std::ofstream chain_tex("chain.tex"), verified_tex("chain_verified.tex");
write_chain_block(chain_tex, "planar chain (joints about $x$)", planar, eval_columns, true);
write_chain_block(chain_tex, "spatial chain (joints about $x$, $y$, $z$ in turn)", spatial, eval_columns, true);
write_chain_block(verified_tex, "planar chain", planar, verified_columns, false);
write_chain_block(verified_tex, "spatial chain", spatial, verified_columns, false);
#line 1934 "lit/trace.nw"
}
