// Tangled from lit/tmivp.nw by notangle; do not edit: edit lit/tmivp.nw and run make tangle.
#line 1855 "lit/tmivp.nw"
// make bench: the Taylor-model IVP solver on the paper's double pendulum.
#include <chrono>
#include <cstdio>
#include <string>
#include "verimob/tm_ivp.hpp"
#include "verimob/models/double_pendulum.hpp"
using namespace verimob;

static IVector initial_box() {
    return paper_initial_box();             // models/double_pendulum.hpp
}
// <<Run the solver at one order>>
#line 1909 "lit/tmivp.nw"
template <class Fn>
static void run_order(const char* label, const Fn& f, int order, const TaylorModelIvpOptions& rc, int q = 4,
                      bool ldb = true) {
    TaylorModelIvpOptions o = rc;
    o.order = order;
    o.tolerance = order <= 3 ? 1e-9 : order <= 5 ? 1e-11 : order <= 8 ? 1e-14 : 1e-16;
    o.jacobian_order = std::min(q, order);          // the solver refuses q > order
    o.ldb_enclosures = ldb;
    const auto start = std::chrono::steady_clock::now();
    const TaylorModelIntegrator<Fn> s(f, o);
    const IvpResult full = s.integrate(initial_box(), 0.0, 2.0);
    const IvpResult part = s.integrate(initial_box(), 0.0, 0.4);
    std::printf("%-21s %-14s q %d order %2d tol %.0e: break-down %.3f s, CPU [0,0.4] %.3f s, %5zu steps, "
                "w(psi1) at 0.1..0.4:", label, remainder_control(rc).c_str(), o.jacobian_order, order, o.tolerance, full.t_reached,
                part.cpu_seconds, full.steps.size());
    for (double t : {0.1, 0.2, 0.3, 0.4}) std::printf(" %.3e", t <= full.t_reached ? width(full.at(t)(0)) : HUGE_VAL);
    std::printf("  (%.1f s)\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

#line 1868 "lit/tmivp.nw"
int main(int argc, char** argv) {
    const bool full = argc > 1 && std::string(argv[1]) == "--full";
    std::printf("Taylor-model solver on the transmission-element model:\n");
    const ModelFamily<DoublePendulum, DoublePendulumParams> elements;
    const TaylorModelIvpOptions qr, parallelepiped = [] { TaylorModelIvpOptions o; o.remainder_basis = BasisKind::Parallelepiped; return o; }();
    const TaylorModelIvpOptions interval = [] { TaylorModelIvpOptions o; o.linear_remainder = false; return o; }();
    if (!full) {
        for (const TaylorModelIvpOptions& rc : {qr, interval}) run_order("elements", elements, 12, rc);
        run_order("formula", DoublePendulumFormula{}, 12, qr);
        return 0;
    }
    for (const TaylorModelIvpOptions& rc : {qr, interval})
        for (int order : {3, 5, 8, 12}) run_order("elements", elements, order, rc);
    run_order("elements", elements, 12, parallelepiped);
    run_order("elements, naive boxes", elements, 12, qr, 4, false);
    run_order("formula", DoublePendulumFormula{}, 12, qr);
    run_order("formula", DoublePendulumFormula{}, 12, interval);
    std::printf("\nThe order q of the flow's Jacobian (QR remainder, formula, order 12):\n");
    for (int q : {1, 2, 3, 4, 6, 8}) run_order("formula", DoublePendulumFormula{}, 12, qr, q);
    
// <<Split the element model's initial box towards t = 5>>
#line 1897 "lit/tmivp.nw"
std::printf("\nSplit initial box, elements, QR remainder, order 12, towards t = 5 (two threads):\n");
for (int pieces : {8, 32, 128}) {
    const auto start = std::chrono::steady_clock::now();
    const SplitResult r = integrate_split_tm(elements, initial_box(), 0.0, 5.0, qr, pieces);
    std::printf("  at most %3d pieces: verified to t = %.3f s with %zu pieces, wall %.1f s", pieces, r.t_reached,
                r.pieces.size(), r.wall_seconds);
    if (r.t_reached >= 3.0) std::printf(", width of psi1 at t = 3: %.3f", width(r.hull_at(3.0)(0)));
    std::printf("  (%.1f s)\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}
#line 1888 "lit/tmivp.nw"
}
