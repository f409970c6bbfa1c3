// Tangled from lit/tmivp.nw by notangle; do not edit: edit lit/tmivp.nw and run make tangle.
#line 1519 "lit/tmivp.nw"
// The paper's Sec. 2.4 with the Taylor-model solver (TMoRiOTIntegrator).
#include "verimob/tm_ivp.hpp"
#include "support/paper_runs.hpp"
using namespace verimob;

namespace {
// <<Run the Taylor-model solver and collect its Table 2 figures>>
#line 1558 "lit/tmivp.nw"
using Row = verimob::book::Table2Row;

template <class Fn>
Row run(const std::string& label, const std::string& csv, const Fn& f, int pieces, const TaylorModelIvpOptions& o) {
    const SplitResult full = integrate_split_tm(f, paper_initial_box(), 0.0, 2.0, o, pieces, double_pendulum_state_names());
    const SplitResult part = integrate_split_tm(f, paper_initial_box(), 0.0, 0.4, o, pieces, double_pendulum_state_names());
    full.pieces.front().write_csv(csv);
    double cpu = 0.0;
    std::size_t steps = 0;
    for (const IvpResult& r : part.pieces) cpu += r.cpu_seconds;
    for (const IvpResult& r : full.pieces) steps += r.steps.size();
    Row row{label, full.t_reached, cpu, steps, to_string(full.status), {}};
    for (int i = 0; i < 4; ++i) {
        const double t = 0.1 * (i + 1);
        row.width[i] = t <= full.t_reached ? width(full.hull_at(t)(0)) : HUGE_VAL;
    }
    return row;
}
// <<Write the figures of a Taylor-model run for the book>>
#line 1619 "lit/tmivp.nw"
void write_values(verimob::book::BookValues& v, const std::string& key, const Row& r) {
    v.number(key + "-breakdown", r.breakdown, "%.3f");
    v.number(key + "-cpu", r.cpu_04, "%.2g");
    v.number(key + "-steps", double(r.steps), "%.0f");
    v.number(key + "-w04", r.width[3], "%.3g");
}
// <<Run the solver against its order and its remainder control>>
#line 1636 "lit/tmivp.nw"
template <class Fn>
void write_order_rows(verimob::book::BookValues& v, const Fn& f, const Row& qr12, const Row& plain12) {
    std::ofstream tex("orders.tex");
    auto line = [&](int order, double tol, const Row& a, const Row& b) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%d & $10^{%.0f}$ & %.3f & %.3f & %zu & %.3f & %.3f & %zu \\\\\n", order,
                      std::log10(tol), a.breakdown, a.cpu_04, a.steps, b.breakdown, b.cpu_04, b.steps);
        tex << buf;
    };
    for (int order : {5, 8}) {
        TaylorModelIvpOptions a, b;
        a.order = b.order = order;
        a.tolerance = b.tolerance = order <= 5 ? 1e-11 : 1e-14;
        b.linear_remainder = false;
        const std::string o = std::to_string(order);
        const Row ra = run("elements, order " + o, "tm_order" + o + ".csv", f, 1, a);
        const Row rb = run("elements, interval, order " + o, "tm_order" + o + "_interval.csv", f, 1, b);
        write_values(v, "order" + o, ra);
        write_values(v, "order" + o + "-interval", rb);
        line(order, a.tolerance, ra, rb);
    }
    line(12, TaylorModelIvpOptions{}.tolerance, qr12, plain12);
}
// <<Run the solver against the order of the flow's Jacobian>>
#line 1666 "lit/tmivp.nw"
template <class Fn>
void write_jacobian_order_rows(verimob::book::BookValues& v, const Fn& f, const Row& q4) {
    std::string head = "$q$", breakdown = "break-down", cpu = "CPU $[0,0.4]$";
    for (int q : {1, 2, 3, 4, 6, 8}) {
        TaylorModelIvpOptions o;
        o.jacobian_order = q;
        const Row r = q == 4 ? q4 : run("formula, q = " + std::to_string(q), "tm_q" + std::to_string(q) + ".csv", f, 1, o);
        write_values(v, "q" + std::to_string(q), r);
        char buf[64];
        std::snprintf(buf, sizeof buf, " & %d", q), head += buf;
        std::snprintf(buf, sizeof buf, " & %.3f", r.breakdown), breakdown += buf;
        std::snprintf(buf, sizeof buf, " & %.3f", r.cpu_04), cpu += buf;
    }
    std::ofstream("jacobian_order.tex") << head << " \\\\\n\\midrule\n" << breakdown << " \\\\\n" << cpu << " \\\\\n";
}
#line 1529 "lit/tmivp.nw"
}  // namespace

int main() {
    const ModelFamily<DoublePendulum, DoublePendulumParams> elements;
    const DoublePendulumFormula formula;
    TaylorModelIvpOptions qr, plain;                 // qr: the default
    plain.linear_remainder = false;
    const Row rows[] = {
        run("elements, QR remainder", "tm_elements.csv", elements, 1, qr),
        run("formula, QR remainder", "tm_formula.csv", formula, 1, qr),
        run("elements, QR, 2 pieces", "tm_elements_split.csv", elements, 2, qr),
        run("formula, QR, 2 pieces", "tm_formula_split.csv", formula, 2, qr),
        run("elements, interval rem.", "tm_elements_interval.csv", elements, 1, plain),
        run("formula, interval rem.", "tm_formula_interval.csv", formula, 1, plain),
        run("elements, interval, 2 pieces", "tm_elements_interval_split.csv", elements, 2, plain),
        run("elements, QR, untraced", "tm_elements_untraced.csv", elements.untraced(), 1, qr),
    };
    
// <<Print and write the Taylor-model rows of Table 2>>
#line 1579 "lit/tmivp.nw"
std::printf("%-30s %10s %10s %6s %10s %10s %10s %10s  %s\n", "TMoRiOT (ours, order 12)", "break-down",
            "CPU[0,.4]", "steps", "w(0.1)", "w(0.2)", "w(0.3)", "w(0.4)", "status");
std::ofstream tex("table.tex");
for (const Row& r : rows) {
    std::printf("%-30s %10.3f %9.4fs %6zu %10.3e %10.3e %10.3e %10.3e  %s\n", r.model.c_str(), r.breakdown,
                r.cpu_04, r.steps, r.width[0], r.width[1], r.width[2], r.width[3], r.status.c_str());
    char line[512];
    std::snprintf(line, sizeof line, "Taylor models, %s & %.3f & %.3f & %zu & %.2e & %.2e & %.2e & %.2e \\\\\n",
                  r.model.c_str(), r.breakdown, r.cpu_04, r.steps, r.width[0], r.width[1], r.width[2],
                  r.width[3]);
    tex << line;
}
#line 1547 "lit/tmivp.nw"
    
// <<Write the figures of every Taylor-model run for the book>>
#line 1599 "lit/tmivp.nw"
verimob::book::BookValues values("double_pendulum_tm");
const char* keys[] = {"elements", "formula", "elements-split", "formula-split",
                      "elements-interval", "formula-interval", "elements-interval-split", "elements-untraced"};
for (int i = 0; i < 8; ++i) write_values(values, keys[i], rows[i]);
{
    const IvpResult r = TaylorModelIntegrator(elements, qr).integrate(paper_initial_box(), 0.0, 1.0, double_pendulum_state_names());
    values.number("elements-w1", width(r.at(1.0)(0)), "%.4g");
}
TaylorModelIvpOptions parallelepiped;
parallelepiped.remainder_basis = BasisKind::Parallelepiped;
write_values(values, "elements-parallelepiped",
             run("elements, parallelepiped", "tm_elements_parallelepiped.csv", elements, 1, parallelepiped));
TaylorModelIvpOptions order16;
order16.order = 16;
write_values(values, "formula-order16", run("formula, order 16", "tm_formula_order16.csv", formula, 1, order16));
write_order_rows(values, elements, rows[0], rows[4]);
write_jacobian_order_rows(values, formula, rows[1]);
#line 1548 "lit/tmivp.nw"
}
