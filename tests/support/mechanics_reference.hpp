// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 2636 "lit/mechanics.nw"
// tests/support/mechanics_reference.hpp — 200-bit Lagrange references for spatial chains (lit/mechanics.nw).
#pragma once
#include <array>
#include <functional>
#include <vector>
#include "big.hpp"

namespace verimob::test {
// <<Define the 200-bit vector algebra of the reference>>
#line 2650 "lit/mechanics.nw"
using BVec = std::array<Big, 3>;
using BMat = std::array<BVec, 3>;          // row-major
inline BMat bmul(const BMat& A, const BMat& B) {
    BMat C;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
    return C;
}
inline BVec bmul(const BMat& A, const BVec& v) {
    BVec r;
    for (int i = 0; i < 3; ++i) r[i] = A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2];
    return r;
}
inline BVec badd(const BVec& a, const BVec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline BMat brot(int axis, const Big& q) {          // rotation by q about coordinate axis 0, 1, 2
    BMat R;
    for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) R[i][j] = Big(i == j ? 1.0 : 0.0);
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    R[i][i] = cos(q); R[j][j] = cos(q); R[i][j] = -sin(q); R[j][i] = sin(q);
    return R;
}
inline BMat brot(const BVec& u, const Big& q) {     // Rodrigues, u a unit vector
    const Big c = cos(q), s = sin(q), one_c = Big(1.0) - c;
    BMat R;
    for (int a = 0; a < 3; ++a) for (int b = 0; b < 3; ++b) R[a][b] = one_c * u[a] * u[b] + (a == b ? c : Big(0.0));
    R[1][2] = R[1][2] - s * u[0]; R[2][1] = R[2][1] + s * u[0];
    R[2][0] = R[2][0] - s * u[1]; R[0][2] = R[0][2] + s * u[1];
    R[0][1] = R[0][1] - s * u[2]; R[1][0] = R[1][0] + s * u[2];
    return R;
}
// <<Evaluate Lagrange's equations in 200-bit arithmetic>>
#line 2683 "lit/mechanics.nw"
using PositionFn = std::function<BVec(const std::vector<Big>&)>;
using RotationFn = std::function<BMat(const std::vector<Big>&)>;
struct RefBody { Big m; BMat I; PositionFn p; RotationFn R; };
struct RefPointForce { BVec force, moment; PositionFn p; RotationFn R; };      // F, N in K0 at p(q)
struct LagrangeModel {
    std::vector<RefBody> bodies;
    Big g;                                                               // gravity along -z
    std::function<Big(const std::vector<Big>&)> extra_potential;          // may be empty
    std::function<std::vector<Big>(const std::vector<Big>&, const std::vector<Big>&)> nonconservative;
    std::vector<RefPointForce> point_forces;                              // Q += J^T F + Omega^T N
};
struct LagrangeResult { std::vector<std::vector<Big>> M; std::vector<Big> Q; };

inline std::vector<Big> shifted(std::vector<Big> q, std::size_t i, const Big& h) { q[i] = q[i] + h; return q; }

// <<Form the 200-bit position and angular Jacobians of a point>>
#line 2704 "lit/mechanics.nw"
struct RefJacobians { std::vector<BVec> J, W; };                      // d p / d q_i and Omega_i, in K0
inline RefJacobians reference_jacobians(const PositionFn& p, const RotationFn& Rf, const std::vector<Big>& q,
                                        const Big& h) {
    const std::size_t n = q.size();
    const Big two_h = Big(2.0) * h;
    RefJacobians r{std::vector<BVec>(n), std::vector<BVec>(n)};
    const BMat R = Rf(q);
    BMat Rt; for (int a = 0; a < 3; ++a) for (int c = 0; c < 3; ++c) Rt[a][c] = R[c][a];
    for (std::size_t i = 0; i < n; ++i) {
        const BVec pp = p(shifted(q, i, h)), pm = p(shifted(q, i, -h));
        const BMat Rp = Rf(shifted(q, i, h)), Rm = Rf(shifted(q, i, -h));
        BMat dR;
        for (int a = 0; a < 3; ++a) {
            r.J[i][a] = (pp[a] - pm[a]) / two_h;
            for (int c = 0; c < 3; ++c) dR[a][c] = (Rp[a][c] - Rm[a][c]) / two_h;
        }
        const BMat S = bmul(dR, Rt);                                   // [Omega_i]x
        r.W[i] = {S[2][1], S[0][2], S[1][0]};
    }
    return r;
}
// <<Form the 200-bit mass matrix from position Jacobians>>
#line 2728 "lit/mechanics.nw"
inline std::vector<std::vector<Big>> reference_mass_matrix(const LagrangeModel& m, const std::vector<Big>& q) {
    const std::size_t n = q.size();
    std::vector<std::vector<Big>> M(n, std::vector<Big>(n, Big(0.0)));
    for (const RefBody& b : m.bodies) {
        const auto [J, W] = reference_jacobians(b.p, b.R, q, Big("1e-25"));
        const BMat R = b.R(q);
        BMat Rt; for (int r = 0; r < 3; ++r) for (int c = 0; c < 3; ++c) Rt[r][c] = R[c][r];
        const BMat Iw = bmul(bmul(R, b.I), Rt);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) {
                const BVec IWj = bmul(Iw, W[j]);
                M[i][j] = M[i][j] + b.m * (J[i][0] * J[j][0] + J[i][1] * J[j][1] + J[i][2] * J[j][2]) +
                          (W[i][0] * IWj[0] + W[i][1] * IWj[1] + W[i][2] * IWj[2]);
            }
    }
    return M;
}
// <<Form the 200-bit generalised forces from Lagrange's equations>>
#line 2748 "lit/mechanics.nw"
inline Big reference_potential(const LagrangeModel& m, const std::vector<Big>& q) {
    Big V(0.0);
    for (const RefBody& b : m.bodies) V = V + b.m * m.g * b.p(q)[2];
    if (m.extra_potential) V = V + m.extra_potential(q);
    return V;
}
inline LagrangeResult reference_equations(const LagrangeModel& m, const std::vector<Big>& q,
                                          const std::vector<Big>& qd) {
    const std::size_t n = q.size();
    const Big h("1e-15"), two_h = Big(2.0) * h;
    LagrangeResult r{reference_mass_matrix(m, q), std::vector<Big>(n, Big(0.0))};
    std::vector<std::vector<std::vector<Big>>> dM(n);                  // dM[k][i][j] = dM_ij/dq_k
    for (std::size_t k = 0; k < n; ++k) {
        const auto Mp = reference_mass_matrix(m, shifted(q, k, h)), Mm = reference_mass_matrix(m, shifted(q, k, -h));
        dM[k].assign(n, std::vector<Big>(n));
        for (std::size_t i = 0; i < n; ++i) for (std::size_t j = 0; j < n; ++j) dM[k][i][j] = (Mp[i][j] - Mm[i][j]) / two_h;
    }
    std::vector<Big> Qnc = m.nonconservative ? m.nonconservative(q, qd) : std::vector<Big>(n, Big(0.0));
    for (const RefPointForce& F : m.point_forces) {
        const auto [J, W] = reference_jacobians(F.p, F.R, q, Big("1e-25"));
        for (std::size_t i = 0; i < n; ++i)
            for (int a = 0; a < 3; ++a) Qnc[i] = Qnc[i] + J[i][a] * F.force[a] + W[i][a] * F.moment[a];
    }
    for (std::size_t i = 0; i < n; ++i) {
        Big s(0.0);
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t k = 0; k < n; ++k) s = s + (dM[k][i][j] - Big(0.5) * dM[i][j][k]) * qd[j] * qd[k];
        const Big dV = (reference_potential(m, shifted(q, i, h)) - reference_potential(m, shifted(q, i, -h))) / two_h;
        r.Q[i] = Qnc[i] - s - dV;
    }
    return r;
}
#line 2646 "lit/mechanics.nw"
}  // namespace verimob::test
