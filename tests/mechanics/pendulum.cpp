// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 2790 "lit/mechanics.nw"
#include <random>
#include <thread>
#include "verimob/models/double_pendulum.hpp"
#include "../support/prelude.hpp"

namespace {
// <<Compare a double with a 200-bit value>>
#line 2805 "lit/mechanics.nw"
bool close(double x, const Big& ref, double tol) {
    const double r = ref.to_double();
    return std::fabs(x - r) <= tol * std::max(1.0, std::fabs(r));
}
DoublePendulumEquations<Big> big_closed_form(const Eigen::VectorXd& x, const DoublePendulumParams& p) {
    return double_pendulum_equations<Big>(Big(x(0)), Big(x(1)), Big(x(2)), Big(x(3)), Big(mid(p.m1)),
                                          Big(mid(p.m2)), Big(mid(p.l1)), Big(mid(p.l2)), Big("9.81"));
}
#line 2797 "lit/mechanics.nw"
}  // namespace

// <<Test the double pendulum against the closed form in double>>
#line 2816 "lit/mechanics.nw"
TEST_CASE("double pendulum: M and Q agree with the Lagrange closed form", "[mechanics][pendulum]") {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> angle(-3.2, 3.2), rate(-4.0, 4.0), par(0.3, 2.5);
    for (int trial = 0; trial < 400; ++trial) {
        DoublePendulumParams p;
        if (trial % 2) p = {Interval(par(rng)), Interval(par(rng)), Interval(par(rng)), Interval(par(rng)), Interval("9.81")};
        DoublePendulum<double> model(p);
        Eigen::VectorXd x(4); x << angle(rng), angle(rng), rate(rng), rate(rng);
        Eigen::MatrixXd M; Eigen::VectorXd Q;
        model.system.equations(x.head(2), x.tail(2), 0.0, M, Q);
        const auto ref = big_closed_form(x, p);
        INFO("state " << x.transpose() << ", trial " << trial);
        CHECK(close(M(0, 0), ref.M11, 1e-13)); CHECK(close(M(0, 1), ref.M12, 1e-13));
        CHECK(close(M(1, 0), ref.M12, 1e-13)); CHECK(close(M(1, 1), ref.M22, 1e-13));
        CHECK(close(Q(0), ref.Q1, 1e-13));     CHECK(close(Q(1), ref.Q2, 1e-13));
        const Eigen::VectorXd qdd = model.system.accelerations(x.head(2), x.tail(2), 0.0);
        const Big det = ref.M11 * ref.M22 - ref.M12 * ref.M12;
        CHECK(close(qdd(0), (ref.M22 * ref.Q1 - ref.M12 * ref.Q2) / det, 1e-12));
        CHECK(close(qdd(1), (ref.M11 * ref.Q2 - ref.M12 * ref.Q1) / det, 1e-12));
    }
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2);        // the unit pendulum at rest
    const Eigen::MatrixXd M0 = DoublePendulum<double>().system.mass_matrix(q0);
    CHECK(M0(0, 0) == 5.0); CHECK(M0(0, 1) == 2.0); CHECK(M0(1, 1) == 1.0);
}
// <<Test that interval evaluations contain the point evaluations>>
#line 2856 "lit/mechanics.nw"
TEST_CASE("double pendulum: interval evaluation over boxes contains point evaluations", "[mechanics][pendulum][interval]") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-3.0, 3.0), unit(0.0, 1.0);
    for (bool uncertain_mass : {false, true}) {
        DoublePendulumParams p;
        if (uncertain_mass) p.m1 = Interval("[0.99, 1.01]");
        ModelFamily<DoublePendulum, DoublePendulumParams> family(p);
        for (int trial = 0; trial < 200; ++trial) {
            Eigen::VectorXd c(4); c << angle(rng), angle(rng), rate(rng), rate(rng);
            IVector box(4);
            for (int i = 0; i < 4; ++i) box(i) = Interval(c(i) - 1e-6, c(i) + 1e-6);
            const IVector f = family(box, Interval(0.0));
            for (int s = 0; s < 8; ++s) {
                Eigen::VectorXd x(4);
                for (int i = 0; i < 4; ++i) x(i) = box(i).lower() + unit(rng) * (box(i).upper() - box(i).lower());
                DoublePendulumParams ps = p;
                ps.m1 = Interval(uncertain_mass ? 0.99 + 0.02 * unit(rng) : 1.0);
                const auto ref = big_closed_form(x, ps);
                const Big det = ref.M11 * ref.M22 - ref.M12 * ref.M12;
                INFO("box centre " << c.transpose() << ", point " << x.transpose());
                CHECK(verimob::test::inside((ref.M22 * ref.Q1 - ref.M12 * ref.Q2) / det, f(2).lower(), f(2).upper()));
                CHECK(verimob::test::inside((ref.M11 * ref.Q2 - ref.M12 * ref.Q1) / det, f(3).lower(), f(3).upper()));
                if (!uncertain_mass) CHECK(contains(f, family(Eigen::VectorXd(x), 0.0)));
            }
            if (!uncertain_mass) CHECK(max_width(f) < 1e-3);
        }
    }
}
// <<Test the model family>>
#line 2891 "lit/mechanics.nw"
TEST_CASE("model family: dimension, names, caching per arithmetic, shared copies", "[mechanics][family]") {
    ModelFamily<DoublePendulum, DoublePendulumParams> family;
    CHECK(family.dim() == 4);
    CHECK(family.state_names() == std::vector<std::string>{"psi1", "psi2", "psi1d", "psi2d"});
    CHECK(&family.model<double>() == &family.model<double>());
    const ModelFamily<DoublePendulum, DoublePendulumParams> copy = family;
    CHECK(&copy.model<double>() == &family.model<double>());       // immutable: shared, not copied
    CHECK(&copy.model<Interval>() == &family.model<Interval>());
    Eigen::VectorXd x(4); x << 0.1, 0.2, 0.3, 0.4;
    CHECK(copy(x, 0.0) == family(x, 0.0));
    const Eigen::MatrixXd M = family.mass_matrix(Eigen::VectorXd(x.head(2)));
    CHECK(M(0, 0) == Approx(3.0 + 2.0 * std::cos(0.2)).epsilon(1e-15));
    const Eigen::VectorXd Q = family.generalized_forces(Eigen::VectorXd(x.head(2)), Eigen::VectorXd(x.tail(2)), 0.0);
    CHECK(Q.size() == 2);
    const IVector xi = x.cast<Interval>();
    CHECK(contains(family(xi, Interval(0.0)), family(x, 0.0)));
}

TEST_CASE("model family: two threads evaluate one model at once", "[mechanics][family]") {
    const ModelFamily<DoublePendulum, DoublePendulumParams> family;
    std::vector<Eigen::VectorXd> states;
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < 200; ++i) { Eigen::VectorXd x(4); x << u(rng), u(rng), u(rng), u(rng); states.push_back(x); }
    std::vector<Eigen::VectorXd> alone, first(states.size()), second(states.size());
    for (const auto& x : states) alone.push_back(family(x, 0.0));
    std::thread other([&] { for (std::size_t i = 0; i < states.size(); ++i) second[i] = family(states[i], 0.0); });
    for (std::size_t i = 0; i < states.size(); ++i) first[i] = family(states[i], 0.0);
    other.join();
    for (std::size_t i = 0; i < states.size(); ++i) {
        CHECK(first[i] == alone[i]);
        CHECK(second[i] == alone[i]);
    }
}
