// Tangled from lit/closedloop.nw by notangle; do not edit: edit lit/closedloop.nw and run make tangle.
#line 2130 "lit/closedloop.nw"
// tests/support/four_bar_reference.hpp — the planar four-bar in 200-bit arithmetic (lit/closedloop.nw).
#pragma once
#include <cmath>
#include <stdexcept>
#include "big.hpp"

namespace verimob::test {
struct FourBarReference {
    Big l1{1.0}, l2{1.0}, d{1.0}, coupler{"1.2"}, m1{1.0}, m2{1.0}, g{"9.81"};
    
// <<Solve the closure of the four-bar by Newton's method in 200 bits>>
#line 2146 "lit/closedloop.nw"
Big gap(const Big& p1, const Big& p2) const {                      // |K5 - K2|^2 - l^2
    const Big dy = d + l2 * sin(p2) - l1 * sin(p1), dz = l1 * cos(p1) - l2 * cos(p2);
    return dy * dy + dz * dz - coupler * coupler;
}
Big phi2(const Big& p1, double guess) const {
    Big p2(guess);
    for (int k = 0; k < 60; ++k) {
        const Big dy = d + l2 * sin(p2) - l1 * sin(p1), dz = l1 * cos(p1) - l2 * cos(p2);
        const Big slope = Big(2.0) * (dy * l2 * cos(p2) + dz * l2 * sin(p2));
        const Big step = gap(p1, p2) / slope;
        p2 = p2 - step;
        if (cmp(abs(step), 1e-55) < 0) return p2;
    }
    throw std::runtime_error("FourBarReference: Newton's method did not converge");
}
#line 2140 "lit/closedloop.nw"
    
// <<Differentiate the dependent angle and form Lagrange's equations>>
#line 2164 "lit/closedloop.nw"
struct Derivatives { Big p2, d1, d2; };                              // phi2, phi2', phi2''
Derivatives derivatives(const Big& p1, double guess) const {
    const Big h1("1e-20"), h2("1e-15");
    const Big p2 = phi2(p1, guess);
    const Big d1 = (phi2(p1 + h1, guess) - phi2(p1 - h1, guess)) / (Big(2.0) * h1);
    const Big d2 = (phi2(p1 + h2, guess) - Big(2.0) * p2 + phi2(p1 - h2, guess)) / (h2 * h2);
    return {p2, d1, d2};
}
void equations(const Big& p1, const Big& p1d, double guess, Big& M, Big& Q) const {
    const Derivatives D = derivatives(p1, guess);
    M = m1 * l1 * l1 + m2 * l2 * l2 * D.d1 * D.d1;
    const Big dM = Big(2.0) * m2 * l2 * l2 * D.d1 * D.d2;
    const Big dV = g * (m1 * l1 * sin(p1) + m2 * l2 * sin(D.p2) * D.d1);
    Q = -(Big(0.5) * dM * p1d * p1d) - dV;
}
#line 2141 "lit/closedloop.nw"
};
}  // namespace verimob::test
