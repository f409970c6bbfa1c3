// Tangled from lit/lohner.nw by notangle; do not edit: edit lit/lohner.nw and run make tangle.
#line 1262 "lit/lohner.nw"
// The paper's Sec. 2.4: the double pendulum with an uncertain initial angle, Lohner's method.
#include "verimob/lohner.hpp"
#include "support/paper_runs.hpp"
using namespace verimob;

namespace {
// <<Run one model and collect its Table 2 figures>>
#line 1296 "lit/lohner.nw"
using Row = verimob::book::Table2Row;

template <class Fn>
Row run(const std::string& label, const std::string& csv, const Fn& f, LohnerOptions options = {}) {
    options.stop_at = {0.1, 0.2, 0.3, 0.4};     // step ends on the times of the width columns
    const LohnerIntegrator<Fn> solver(f, options);
    const IvpResult full = solver.integrate(paper_initial_box(), 0.0, 2.0, double_pendulum_state_names());
    double cpu = HUGE_VAL;                      // best of three runs over [0, 0.4]
    for (int k = 0; k < 3; ++k)
        cpu = std::min(cpu, solver.integrate(paper_initial_box(), 0.0, 0.4, double_pendulum_state_names()).cpu_seconds);
    full.write_csv(csv);
    Row row{label, full.t_reached, cpu, full.steps.size(), to_string(full.status), {}};
    for (int i = 0; i < 4; ++i) {
        const double t = 0.1 * (i + 1);
        row.width[i] = t <= full.t_reached ? width(full.at(t)(0)) : HUGE_VAL;   // step-end enclosure
    }
    return row;
}
// <<Write the figures of a run for the book>>
#line 1356 "lit/lohner.nw"
void write_values(verimob::book::BookValues& v, const std::string& key, const Row& r) {
    v.number(key + "-breakdown", r.breakdown, "%.3f");
    v.number(key + "-cpu-ms", 1000.0 * r.cpu_04, "%.2g");
    v.number(key + "-steps", double(r.steps), "%.0f");
    v.number(key + "-w04", r.width[3], "%.3g");
    v.text(key + "-status", r.status);
}
// <<Integrate the split initial box and write its row>>
#line 1366 "lit/lohner.nw"
template <class Fn>
void split_row(verimob::book::BookValues& v, std::ofstream& tex, const std::string& key,
               const std::string& label, const Fn& f, int pieces, int initial) {
    const SplitResult r = integrate_split(f, paper_initial_box(), 0.0, 2.0, LohnerOptions{}, pieces, initial);
    std::printf("%-34s %zu pieces: break-down %.3f s, wall %.2f s (2 threads)\n", label.c_str(),
                r.pieces.size(), r.t_reached, r.wall_seconds);
    char line[256];
    std::snprintf(line, sizeof line, "%s & %.3f & %.1f & %zu \\\\\n", label.c_str(), r.t_reached,
                  r.wall_seconds, r.pieces.size());
    tex << line;
    v.number("split-" + key + "-breakdown", r.t_reached, "%.3f");
    v.number("split-" + key + "-wall", r.wall_seconds, "%.2g");
    v.number("split-" + key + "-pieces", double(r.pieces.size()), "%.0f");
}
// <<Bound the true spread from below by sampled point solutions>>
#line 1390 "lit/lohner.nw"
template <class Fn>
void write_sampled_spread(verimob::book::BookValues& v, const Fn& f) {
    LohnerOptions options;
    options.stop_at = {0.4, 1.0};
    const IVector box = paper_initial_box();
    const double lo = box(0).lower(), hi = box(0).upper();
    for (double t : {0.4, 1.0}) {
        double max_lo = -HUGE_VAL, min_hi = HUGE_VAL;
        for (int k = 0; k <= 8; ++k) {
            IVector x0 = box;
            x0(0) = Interval(std::clamp(lo + (hi - lo) * k / 8.0, lo, hi));
            const IvpResult r = LohnerIntegrator<Fn>(f, options).integrate(x0, 0.0, t, double_pendulum_state_names());
            if (r.t_reached < t) throw std::runtime_error("a point solution broke down before t");
            max_lo = std::max(max_lo, r.at(t)(0).lower());
            min_hi = std::min(min_hi, r.at(t)(0).upper());
        }
        std::printf("spread of psi1 over 9 sampled point solutions at t = %.1f: at least %.4e\n", t, max_lo - min_hi);
        v.number(t < 0.5 ? "spread-04" : "spread-1", max_lo - min_hi, "%.3g");
    }
}
#line 1272 "lit/lohner.nw"
}  // namespace

int main() {
    const ModelFamily<DoublePendulum, DoublePendulumParams> elements;
    const DoublePendulumFormula formula;
    LohnerOptions whole, classic;                 // the Jacobian over the whole box; and QR errors
    whole.jacobian_pieces = classic.jacobian_pieces = 1;
    classic.basis = BasisKind::QR;
    const Row rows[] = {
        run("transmission elements", "awa_elements.csv", elements),
        run("formula, factored det", "awa_formula.csv", formula),
        run("formula, expanded det", "awa_formula_expanded.csv",
            DoublePendulumFormula{DoublePendulumParams{}, DeterminantForm::Expanded}),
        run("elements, one Jacobian box", "awa_elements_whole.csv", elements, whole),
        run("elements, QR errors, one box", "awa_elements_classic.csv", elements, classic),
        run("elements, untraced", "awa_elements_untraced.csv", elements.untraced()),
    };
    
// <<Print and write the Table 2 comparison>>
#line 1317 "lit/lohner.nw"
std::printf("%-24s %10s %10s %6s %10s %10s %10s %10s  %s\n", "Lohner (order 20)", "break-down",
            "CPU[0,.4]", "steps", "w(0.1)", "w(0.2)", "w(0.3)", "w(0.4)", "status");
std::printf("%-24s %10.3f %10s %6s %10s %10s %10s %10s\n", "paper (SMARTMOBILE)", 0.420, "5 s", "-", "-",
            "-", "-", "-");
std::ofstream tex("table.tex");
for (const Row& r : rows) {
    std::printf("%-24s %10.3f %9.4fs %6zu %10.3e %10.3e %10.3e %10.3e  %s\n", r.model.c_str(), r.breakdown,
                r.cpu_04, r.steps, r.width[0], r.width[1], r.width[2], r.width[3], r.status.c_str());
    char line[512];
    std::snprintf(line, sizeof line, "%s & %.3f & %.3f & %zu", r.model.c_str(), r.breakdown, r.cpu_04, r.steps);
    tex << line;
    for (double w : r.width) {                    // a time after break-down has no width
        std::snprintf(line, sizeof line, w == HUGE_VAL ? " & --" : " & %.2e", w);
        tex << line;
    }
    tex << " \\\\\n";
}
#line 1290 "lit/lohner.nw"
    
// <<Write the figures of every run for the book>>
#line 1344 "lit/lohner.nw"
verimob::book::BookValues values("double_pendulum_awa");
const char* keys[] = {"elements", "formula", "formula-expanded", "elements-whole", "elements-classic",
                      "elements-untraced"};
for (int i = 0; i < 6; ++i) write_values(values, keys[i], rows[i]);
write_values(values, "formula-whole", run("formula, one Jacobian box", "awa_formula_whole.csv", formula, whole));
write_values(values, "formula-classic", run("formula, QR errors, one box", "awa_formula_classic.csv", formula, classic));
std::ofstream split_tex("split.tex");
split_row(values, split_tex, "uniform", "formula, 64 uniform pieces", formula, 64, 64);
write_sampled_spread(values, formula);
#line 1291 "lit/lohner.nw"
}
