// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 1792 "lit/sundials.nw"
// tests/support/sundials_gbs.hpp — Gragg-Bulirsch-Stoer extrapolation in 200-bit arithmetic.
#pragma once
#include <array>
#include <vector>
#include "big.hpp"

namespace verimob::test {
template <std::size_t N> using BigState = std::array<Big, N>;

template <std::size_t N>
BigState<N> axpy(const BigState<N>& y, const Big& a, const BigState<N>& x) {
    BigState<N> r;
    for (std::size_t i = 0; i < N; ++i) r[i] = y[i] + a * x[i];
    return r;
}

// One macro step of size H with the substep sequence 2, 4, ..., 2K.
template <std::size_t N, class Rhs>
BigState<N> gbs_step(const Rhs& f, const BigState<N>& y, const Big& H, int K) {
    std::vector<BigState<N>> prev, row;                // rows T_{j-1, .} and T_{j, .}
    for (int j = 0; j < K; ++j) {
        const int n = 2 * (j + 1);
        const Big h = H / Big(double(n)), two_h = Big(2.0) * h;
        BigState<N> z0 = y, z1 = axpy(y, h, f(y));
        for (int m = 1; m < n; ++m) { BigState<N> z2 = axpy(z0, two_h, f(z1)); z0 = z1; z1 = z2; }
        const BigState<N> last = axpy(z1, h, f(z1));
        row.assign(j + 1, BigState<N>{});
        for (std::size_t i = 0; i < N; ++i) row[0][i] = Big(0.5) * (z0[i] + last[i]);
        for (int k = 1; k <= j; ++k) {
            const Big r = Big(double(j + 1)) / Big(double(j - k + 1));     // n_j / n_{j-k}
            const Big denominator = r * r - Big(1.0);
            for (std::size_t i = 0; i < N; ++i)
                row[k][i] = row[k - 1][i] + (row[k - 1][i] - prev[k - 1][i]) / denominator;
        }
        prev = row;
    }
    return prev.back();
}

// y(t_end) from y(0) with macro steps H = t_end / steps.
template <std::size_t N, class Rhs>
BigState<N> gbs_integrate(const Rhs& f, BigState<N> y, double t_end, int steps, int K = 12) {
    const Big H = Big(t_end) / Big(double(steps));
    for (int s = 0; s < steps; ++s) y = gbs_step(f, y, H, K);
    return y;
}
}  // namespace verimob::test
