// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 2575 "lit/sundials.nw"
#include <catch2/catch.hpp>
#include <cstdlib>
#include <sstream>
#include "verimob/sundials.hpp"
#include "../support/sundials_pendulum.hpp"
using namespace verimob;

TEST_CASE("trajectories are written as CSV with a header and exact numbers", "[sundials][csv]") {
    const Trajectory tr = integrate(verimob::test::explicit_pendulum(),
        verimob::test::pendulum_x0(), 0.0,
                                    Output::at(time_grid(0.0, 0.5, 5)), {},
                                        {wrt_parameter("m1"), wrt_initial_value("psi1")});
    std::ostringstream os;
    tr.write_csv(os);
    std::istringstream in(os.str());
    std::string line;
    std::getline(in, line);
    CHECK(line == "t,psi1,psi2,psi1d,psi2d,dpsi1/dm1,dpsi2/dm1,dpsi1d/dm1,dpsi2d/dm1,"
                  "dpsi1/dpsi1_0,dpsi2/dpsi1_0,dpsi1d/dpsi1_0,dpsi2d/dpsi1_0");
    std::size_t k = 0;
    for (; std::getline(in, line); ++k) {
        REQUIRE(k < tr.t.size());
        std::vector<double> v;
        std::istringstream fields(line);
        for (std::string f; std::getline(fields, f, ',');) v.push_back(std::strtod(f.c_str(),
            nullptr));
        REQUIRE(v.size() == 13);
        CHECK(v[0] == tr.t[k]);
        for (int i = 0; i < 4; ++i) {
            CHECK(v[1 + i] == tr.x[k](i));
            CHECK(v[5 + i] == tr.s[k](i, 0));
            CHECK(v[9 + i] == tr.s[k](i, 1));
        }
    }
    CHECK(k == tr.t.size());
    CHECK_THROWS_AS(tr.write_csv("/nonexistent-directory/x.csv"), std::runtime_error);
}
