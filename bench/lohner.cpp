// Tangled from lit/lohner.nw by notangle; do not edit: edit lit/lohner.nw and run make tangle.
#line 1529 "lit/lohner.nw"
// make bench: the Lohner solver on the paper's double pendulum, every remedy and split.
#include <chrono>
#include <cstdio>
#include <string>
#include "verimob/lohner.hpp"
#include "verimob/models/double_pendulum.hpp"
using namespace verimob;

static IVector initial_box() {
    return paper_initial_box();             // models/double_pendulum.hpp
}

static double wall_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
template <class Fn> static void row(const char* label, const Fn& f, LohnerOptions o = {}) {
    const auto start = std::chrono::steady_clock::now();
    const LohnerIntegrator<Fn> s(f, o);
    const IvpResult full = s.integrate(initial_box(), 0.0, 2.0);
    double cpu = HUGE_VAL;                        // best of three runs over [0, 0.4]
    for (int k = 0; k < 3; ++k) cpu = std::min(cpu, s.integrate(initial_box(), 0.0, 0.4).cpu_seconds);
    std::printf("%-34s break-down %.3f s (%s), CPU [0,0.4] %.4f s, %zu steps  (%.1f s)\n", label, full.t_reached,
                to_string(full.status), cpu, full.steps.size(), wall_since(start));
}
template <class Fn> static void split(const char* label, const Fn& f, int pieces, int initial) {
    const auto start = std::chrono::steady_clock::now();
    const SplitResult r = integrate_split(f, initial_box(), 0.0, 2.0, LohnerOptions{}, pieces, initial);
    if (initial == pieces)
        std::printf("%-34s %d uniform pieces: break-down %.3f s, wall %.2f s (2 threads)  (%.1f s)\n", label,
                    pieces, r.t_reached, r.wall_seconds, wall_since(start));
    else
        std::printf("%-34s adaptive from %d to %zu pieces: break-down %.3f s, wall %.2f s  (%.1f s)\n", label,
                    initial, r.pieces.size(), r.t_reached, r.wall_seconds, wall_since(start));
}

int main(int argc, char** argv) {
    const bool full = argc > 1 && std::string(argv[1]) == "--full";
    std::printf("the paper reports for TMoAWAIntegrator (its Table 2): break-down 0.420 s, CPU time 5 s for [0,0.4]\n");
    const DoublePendulumFormula formula;
    const ModelFamily<DoublePendulum, DoublePendulumParams> elements;
    LohnerOptions whole, classic;
    whole.jacobian_pieces = classic.jacobian_pieces = 1;
    classic.basis = BasisKind::QR;
    row("formula, expanded det", DoublePendulumFormula{DoublePendulumParams{}, DeterminantForm::Expanded});
    row("formula, factored det", formula);
    row("formula, one Jacobian box", formula, whole);
    row("formula, QR errors, one box", formula, classic);
    row("transmission elements", elements);
    row("elements, untraced", elements.untraced());
    row("elements, one Jacobian box", elements, whole);
    row("elements, QR errors, one box", elements, classic);
    split("formula, factored det", formula, 64, 64);
    if (!full) return 0;
    split("transmission elements", elements, 64, 64);
    split("transmission elements", elements, 80, 80);
    split("formula, factored det", formula, 128, 16);
}
