// Tangled from lit/guide.nw by notangle; do not edit: edit lit/guide.nw and run make tangle.
#line 745 "lit/guide.nw"
// examples/guide_split.cpp — the cart-pendulum with a split initial box (lit/guide.nw).
#include <cstdio>
#include <ctime>
#include "verimob/lohner.hpp"
#include "guide_cart_pendulum.hpp"
#include "guide_reading.hpp"
using namespace verimob;
using namespace verimob::guide;

int main() {
    verimob::book::BookValues values("guide_split");
    
// <<Read how far a split run came>>
#line 733 "lit/guide.nw"
auto report = [&](const char* key, const SplitResult& r, double cpu) {
    const double w = width(r.hull_at(r.t_reached)(1));
    std::printf("%s: %zu pieces, verified on [0, %g] (%s), width of theta there %.3g rad, %.2f s CPU\n", key,
                r.pieces.size(), r.t_reached, r.t_reached == 3.0 ? "completed" : to_string(r.status), w, cpu);
    values.number(std::string(key) + "-pieces", double(r.pieces.size()), "%.0f");
    values.number(std::string(key) + "-t", r.t_reached, "%.3f");
    values.number(std::string(key) + "-width", w, "%.3g");
    values.number(std::string(key) + "-cpu", cpu, "%.2f");
};
#line 757 "lit/guide.nw"
    
// <<Split the narrow box adaptively and the wide box uniformly>>
#line 716 "lit/guide.nw"
const CartPendulumModel model;
const LohnerOptions options;
const std::clock_t c0 = std::clock();
const SplitResult adaptive = integrate_split(model, narrow_box(), 0.0, 3.0, options, 8, 1, state_names());
const std::clock_t c1 = std::clock();
const SplitResult uniform = integrate_split(model, wide_box(), 0.0, 3.0, options, 32, 32, state_names());
const std::clock_t c2 = std::clock();
report("adaptive", adaptive, double(c1 - c0) / CLOCKS_PER_SEC);
report("uniform", uniform, double(c2 - c1) / CLOCKS_PER_SEC);
#line 758 "lit/guide.nw"
}
