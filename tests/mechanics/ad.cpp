// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 3924 "lit/mechanics.nw"
#include <catch2/catch.hpp>
#include <random>
#include "verimob/ad.hpp"
#include "verimob/models/double_pendulum.hpp"
#include "../support/mechanics_reference.hpp"
using namespace verimob;

namespace {
using Family = ModelFamily<DoublePendulum, DoublePendulumParams>;
// <<Evaluate the double pendulum formula for the AD tests>>
#line 3992 "lit/mechanics.nw"
const DoublePendulumFormula Formula{DoublePendulumParams{}, DeterminantForm::Expanded};
Eigen::VectorXd rk4(const Family& f, Eigen::VectorXd x, double t_end, int steps) {
    const double h = t_end / steps;
    for (int i = 0; i < steps; ++i) {
        const Eigen::VectorXd k1 = f(x, 0.0), k2 = f(Eigen::VectorXd(x + 0.5 * h * k1), 0.0);
        const Eigen::VectorXd k3 = f(Eigen::VectorXd(x + 0.5 * h * k2), 0.0), k4 = f(Eigen::VectorXd(x + h * k3), 0.0);
        x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return x;
}
#line 3934 "lit/mechanics.nw"
}  // namespace

// <<Test param_cast for every arithmetic>>
#line 3943 "lit/mechanics.nw"
TEST_CASE("param_cast gives each arithmetic its view of a parameter", "[mechanics][ad]") {
    const Interval m("[0.99, 1.01]");
    CHECK(param_cast<double>(m) == mid(m));
    CHECK(param_cast<Interval>(m) == m);
    CHECK(param_cast<F<double>>(m).x() == mid(m));
    CHECK(param_cast<F<Interval>>(m).x() == m);
    CHECK(param_cast<T<Interval>>(m)[0] == m);
    CHECK(param_cast<T<Interval>>(m).is_constant());
    CHECK(param_cast<T<F<Interval>>>(m)[0].x() == m);
    CHECK(param_cast<F<double>>(m).size() == 0);              // a constant: no directions
}
// <<Test gradients of f through the elements>>
#line 3957 "lit/mechanics.nw"
TEST_CASE("F<double> Jacobians of f agree with difference quotients; F<Interval> contains them", "[mechanics][ad]") {
    const Family family;
    auto f = [&](const auto& v) { using U = typename std::decay_t<decltype(v)>::Scalar; return family(v, U(0.0)); };
    for (const Eigen::Vector4d& x0 : {Eigen::Vector4d(2.356, -1.728, 0.43, 0.67), Eigen::Vector4d(-0.4, 2.9, -3.0, 1.5)}) {
        const Eigen::VectorXd x = x0;
        const auto [value, J] = value_and_jacobian(f, x);
        CHECK(value == family(x, 0.0));
        const double h = 1e-6;
        for (int j = 0; j < 4; ++j) {
            Eigen::VectorXd xp = x, xm = x;
            xp(j) += h; xm(j) -= h;
            const Eigen::VectorXd dq = (family(xp, 0.0) - family(xm, 0.0)) / (2 * h);
            for (int i = 0; i < 4; ++i) CHECK(std::fabs(J(i, j) - dq(i)) <= 1e-7 * std::max(1.0, std::fabs(dq(i))));
        }
        IVector box(4);
        for (int i = 0; i < 4; ++i) box(i) = Interval(x(i) - 1e-8, x(i) + 1e-8);
        const auto [ivalue, IJ] = value_and_jacobian(f, box);
        CHECK(contains(ivalue, value));
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) CHECK(contains(IJ(i, j), J(i, j)));
    }
}
// <<Test Taylor coefficients of f through the elements>>
#line 4005 "lit/mechanics.nw"
TEST_CASE("Taylor coefficients through the elements: T<double>, T<Interval>, T<F<Interval>>", "[mechanics][ad][taylor]") {
    const Family family;
    Eigen::VectorXd x(4); x << 2.356, -1.728, 0.43, 0.67;
    const int K = 20;
    const auto cd = taylor_coefficients(family, x, 0.0, K);
    const auto cf = taylor_coefficients(Formula, x, 0.0, K);
    const auto ci = taylor_coefficients(family, IVector(x.cast<Interval>()), Interval(0.0), K);
    const auto cfi = taylor_coefficients(Formula, IVector(x.cast<Interval>()), Interval(0.0), K);
    REQUIRE(cd.size() == static_cast<std::size_t>(K + 1));
    double scale = 1.0;
    for (int k = 0; k <= K; ++k, scale *= 0.5)
        for (int i = 0; i < 4; ++i) {
            INFO("coefficient " << k << " of component " << i);
            CHECK(std::fabs(cd[k](i) - cf[k](i)) <= 1e-10 * std::max(1.0, std::fabs(cf[k](i))));
            CHECK(contains(ci[k](i), cd[k](i)));
            CHECK(contains(cfi[k](i), cf[k](i)));
            CHECK(intersect(ci[k](i), cfi[k](i)).has_value());
        }
    const double h = 0.05;
    Eigen::VectorXd series = Eigen::VectorXd::Zero(4);
    for (int k = K; k >= 0; --k) series = series * h + cd[k];
    const Eigen::VectorXd ref = rk4(family, x, h, 500);
    for (int i = 0; i < 4; ++i) CHECK(std::fabs(series(i) - ref(i)) <= 1e-9 * std::max(1.0, std::fabs(ref(i))));
    const auto tj = taylor_coefficient_jacobians(family, IVector(x.cast<Interval>()), Interval(0.0), 6);
    auto f = [&](const auto& v) { using U = typename std::decay_t<decltype(v)>::Scalar; return family(v, U(0.0)); };
    const Eigen::MatrixXd J = value_and_jacobian(f, x).second;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) CHECK(contains(tj.jac[1](i, j), J(i, j)));
}
// <<Test the mean-value enclosure>>
#line 4045 "lit/mechanics.nw"
TEST_CASE("the mean-value enclosure contains the truth and is nearly tight", "[mechanics][ad][interval]") {
    using verimob::test::Big;
    const Family family;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-3.0, 3.0), unit(0.0, 1.0);
    for (int trial = 0; trial < 30; ++trial) {
        Eigen::VectorXd c(4); c << angle(rng), angle(rng), rate(rng), rate(rng);
        IVector box(4);
        for (int i = 0; i < 4; ++i) box(i) = Interval(c(i) - 1e-3, c(i) + 1e-3);
        const IVector mv = mean_value_enclosure(family, box, Interval(0.0));
        const IVector naive = family(box, Interval(0.0));
        double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
        for (int s = 0; s < 200; ++s) {
            Eigen::VectorXd x(4);
            for (int i = 0; i < 4; ++i) x(i) = c(i) + 1e-3 * (s < 16 ? ((s >> i) & 1 ? 1.0 : -1.0) : 2.0 * unit(rng) - 1.0);
            const Big one(1.0);
            const auto r = double_pendulum_equations<Big>(Big(x(0)), Big(x(1)), Big(x(2)), Big(x(3)), one, one, one,
                                                          one, Big("9.81"));
            const auto [a1, a2] = double_pendulum_accelerations(r, one, one, one, one, DeterminantForm::Expanded);
            CHECK(verimob::test::inside(a1, mv(2).lower(), mv(2).upper()));
            CHECK(verimob::test::inside(a2, mv(3).lower(), mv(3).upper()));
            lo[0] = std::min(lo[0], a1.to_double()); hi[0] = std::max(hi[0], a1.to_double());
            lo[1] = std::min(lo[1], a2.to_double()); hi[1] = std::max(hi[1], a2.to_double());
        }
        for (int k = 0; k < 2; ++k) {
            INFO("trial " << trial << ", component " << k);
            CHECK(width(mv(2 + k)) < width(naive(2 + k)));
            CHECK(width(mv(2 + k)) <= 1.2 * (hi[k] - lo[k]));
        }
    }
}
