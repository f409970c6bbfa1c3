// Tangled from lit/lohner.nw by notangle; do not edit: edit lit/lohner.nw and run make tangle.
#line 1268 "lit/lohner.nw"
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
#line 1305 "lit/lohner.nw"
void check_against_references(const IvpResult& r) {
    verimob::test::check_pendulum_run(r, paper_initial_value(), 1);
}
#line 1282 "lit/lohner.nw"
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
