// Tangled from lit/closedloop.nw by notangle; do not edit: edit lit/closedloop.nw and run make tangle.
#line 2430 "lit/closedloop.nw"
// tests/support/spatial_four_bar_reference.hpp — the spatial four-bar in 200-bit arithmetic (lit/closedloop.nw).
#pragma once
#include <array>
#include <stdexcept>
#include <vector>
#include "mechanics_reference.hpp"

namespace verimob::test {
struct SpatialFourBarReference {
    
// <<Write the two branches of the spatial four-bar in 200 bits>>
#line 2447 "lit/closedloop.nw"
using Angles = std::array<Big, 6>;                                    // theta2 .. theta7
struct Pose { BMat R1, R3, R4, R8; BVec K2, K7, KB, K5, K10; };
static BVec vec(const char* x, const char* y, const char* z) { return {Big(x), Big(y), Big(z)}; }
Pose pose(const Big& beta, const Angles& th) const {
    Pose P;
    P.R1 = brot(2, beta);
    P.K2 = bmul(P.R1, vec("0.3", "0", "0"));
    P.R3 = bmul(bmul(bmul(P.R1, brot(0, th[3])), brot(1, th[4])), brot(2, th[5]));
    P.K7 = badd(P.K2, bmul(P.R3, vec("0.5", "0", "0")));
    P.KB = vec("1.3", "0", "-0.6");
    P.R4 = brot(1, th[0]);
    P.K5 = badd(P.KB, bmul(P.R4, vec("0", "0", "0.6")));
    P.R8 = bmul(bmul(P.R4, brot(1, th[1])), brot(2, th[2]));
    P.K10 = badd(P.K5, bmul(P.R8, vec("-0.5", "0", "0")));
    return P;
}
std::array<Big, 6> closure(const Big& beta, const Angles& th) const {
    const Pose P = pose(beta, th);
    const BVec d{P.K10[0] - P.K7[0], P.K10[1] - P.K7[1], P.K10[2] - P.K7[2]};
    auto col = [](const BMat& R, int k) { return BVec{R[0][k], R[1][k], R[2][k]}; };
    auto dotb = [](const BVec& a, const BVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    return {dotb(col(P.R3, 0), d), dotb(col(P.R3, 1), d), dotb(col(P.R3, 2), d),
            dotb(col(P.R3, 0), col(P.R8, 1)), dotb(col(P.R3, 0), col(P.R8, 2)), dotb(col(P.R3, 1), col(P.R8, 2))};
}
#line 2440 "lit/closedloop.nw"
    
// <<Close the spatial loop by Newton's method in 200 bits>>
#line 2474 "lit/closedloop.nw"
Angles close(const Big& beta) const {
    Angles th;                                                      // start at the reference configuration
    for (int it = 0; it < 40; ++it) {
        const auto g = closure(beta, th);
        std::array<std::array<Big, 7>, 6> A;                         // [J | -g]
        const Big h("1e-30");
        for (int j = 0; j < 6; ++j) {
            Angles p = th, m = th;
            p[j] = p[j] + h; m[j] = m[j] - h;
            const auto gp = closure(beta, p), gm = closure(beta, m);
            for (int i = 0; i < 6; ++i) A[i][j] = (gp[i] - gm[i]) / (Big(2.0) * h);
        }
        for (int i = 0; i < 6; ++i) A[i][6] = -g[i];
        
// <<Solve the 200-bit Newton system by Gaussian elimination>>
#line 2497 "lit/closedloop.nw"
for (int k = 0; k < 6; ++k) {
    int pivot = k;
    for (int i = k + 1; i < 6; ++i) if (abs(A[pivot][k]) < abs(A[i][k])) pivot = i;
    std::swap(A[k], A[pivot]);
    for (int i = k + 1; i < 6; ++i) {
        const Big l = A[i][k] / A[k][k];
        for (int j = k; j < 7; ++j) A[i][j] = A[i][j] - l * A[k][j];
    }
}
for (int k = 5; k >= 0; --k) {
    for (int j = k + 1; j < 6; ++j) A[k][6] = A[k][6] - A[k][j] * A[j][6];
    A[k][6] = A[k][6] / A[k][k];
}
#line 2488 "lit/closedloop.nw"
        Big largest(0.0);
        for (int i = 0; i < 6; ++i) { th[i] = th[i] + A[i][6]; if (largest < abs(A[i][6])) largest = abs(A[i][6]); }
        if (cmp(largest, 1e-50) < 0) return th;
    }
    throw std::runtime_error("SpatialFourBarReference: Newton's method did not converge");
}
#line 2441 "lit/closedloop.nw"
    
// <<Hand the bodies of the closed loop to the Lagrange reference>>
#line 2517 "lit/closedloop.nw"
static BMat diag(const char* a, const char* b, const char* c) {
    BMat I;
    for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) I[i][j] = Big(0.0);
    I[0][0] = Big(a); I[1][1] = Big(b); I[2][2] = Big(c);
    return I;
}
LagrangeModel model() const {
    using Q = std::vector<Big>;
    auto P = [this](const Q& q) { return pose(q[0], close(q[0])); };
    LagrangeModel m;
    m.g = Big("9.81");
    m.bodies.push_back({Big("0.2"), diag("1e-5", "1.5e-3", "1.5e-3"),
                        [P](const Q& q) { const Pose p = P(q); return bmul(p.R1, vec("0.15", "0", "0")); },
                        [P](const Q& q) { return P(q).R1; }});
    m.bodies.push_back({Big("0.5"), diag("1e-4", "0.01", "0.01"),
                        [P](const Q& q) { const Pose p = P(q); return badd(p.K2, bmul(p.R3, vec("0.25", "0", "0"))); },
                        [P](const Q& q) { return P(q).R3; }});
    m.bodies.push_back({Big("0.4"), diag("0.012", "0.012", "1e-4"),
                        [P](const Q& q) { const Pose p = P(q); return badd(p.KB, bmul(p.R4, vec("0", "0", "0.3"))); },
                        [P](const Q& q) { return P(q).R4; }});
    m.bodies.push_back({Big("0.5"), diag("1e-4", "0.01", "0.01"),
                        [P](const Q& q) { const Pose p = P(q); return badd(p.K5, bmul(p.R8, vec("-0.25", "0", "0"))); },
                        [P](const Q& q) { return P(q).R8; }});
    return m;
}
#line 2442 "lit/closedloop.nw"
};
}  // namespace verimob::test
