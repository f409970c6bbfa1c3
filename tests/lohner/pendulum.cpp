// Tangled from lit/lohner.nw by notangle; do not edit: edit lit/lohner.nw and run make tangle.
#line 1215 "lit/lohner.nw"
#include <catch2/catch.hpp>
#include <random>
#include "verimob/lohner.hpp"
#include "verimob/models/double_pendulum_formula.hpp"
#include "../support/big.hpp"
#include "../support/ode_reference.hpp"
using namespace verimob;
using verimob::test::Big;

namespace {
IVector paper_initial_value() {
    return paper_initial_box();             // models/double_pendulum.hpp
}
#line 1252 "lit/lohner.nw"
void check_against_references(const IvpResult& r) {
    const IVector x0 = paper_initial_value();
    std::vector<double> starts{x0(0).lower(), x0(0).upper(), mid(x0(0))};
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> u(x0(0).lower(), x0(0).upper());
    for (int i = 0; i < 5; ++i) starts.push_back(u(rng));
    const double h = std::ldexp(1.0, -12);
    for (double psi1 : starts) {
        const verimob::test::BigTrajectory ref(verimob::test::double_pendulum_big,
            {Big(psi1), Big(mid(x0(1))), Big(mid(x0(2))), Big(mid(x0(3)))}, 0.0, h, r.t_reached + h);
        int checked = 0;
        for (const IvpStep& s : r.steps) {
            const auto end = ref.at(s.t1);
            for (int c = 0; c < 4; ++c) {
                INFO("psi1(0) = " << psi1 << ", t = " << s.t1 << ", component " << c << ": " << s.enclosure(c));
                REQUIRE(verimob::test::inside(end[static_cast<std::size_t>(c)], s.enclosure(c).lower(), s.enclosure(c).upper()));
            }
            for (double t = std::ceil(s.t0 / h) * h; t <= s.t1; t += h, ++checked) {
                const auto v = ref.at(t);
                const IVector dense = r.at(t);             // the dense output inside the step
                for (int c = 0; c < 4; ++c) {
                    const auto& vc = v[static_cast<std::size_t>(c)];
                    REQUIRE(verimob::test::inside(vc, s.range(c).lower(), s.range(c).upper()));
                    REQUIRE(verimob::test::inside(vc, dense(c).lower(), dense(c).upper()));
                }
            }
        }
        CHECK(checked > 100);
    }
}
#line 1229 "lit/lohner.nw"
}  // namespace

TEST_CASE("double pendulum (formula): 200-bit solutions lie in every enclosure", "[lohner][pendulum]") {
    const IvpResult r = LohnerIntegrator(DoublePendulumFormula{}).integrate(paper_initial_value(), 0.0, 2.0);
    INFO("break-down at " << r.t_reached << ": " << to_string(r.status) << " " << r.message);
    CHECK(r.t_reached > 0.4);
    check_against_references(r);
}

TEST_CASE("double pendulum (transmission elements): 200-bit solutions lie in every enclosure", "[lohner][pendulum]") {
    const ModelFamily<DoublePendulum, DoublePendulumParams> model;
    const IvpResult r = LohnerIntegrator(model).integrate(paper_initial_value(), 0.0, 2.0);
    INFO("break-down at " << r.t_reached << ": " << to_string(r.status) << " " << r.message);
    CHECK(r.t_reached > 0.4);
    check_against_references(r);
}
