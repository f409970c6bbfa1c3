// Tangled from lit/dae.nw by notangle; do not edit: edit lit/dae.nw and run make tangle.
#line 1033 "lit/dae.nw"
#include "../support/prelude.hpp"
#include <random>
#include <Eigen/Cholesky>
#include <Eigen/QR>
#include "verimob/models/spatial_four_bar_dae.hpp"
// <<Test the spatial four-bar's DAE against its closure function>>
#line 1042 "lit/dae.nw"
TEST_CASE("the spatial four-bar's DAE has the closure of Chapter closedloop as its constraint", "[dae][spatial]") {
    const SpatialFourBarDaeModel model;
    REQUIRE(model.positions() == 7);
    REQUIRE(model.constraints() == 6);
    std::mt19937 rng(20261225);
    std::uniform_real_distribution<double> angle(-0.4, 0.4);
    for (int n = 0; n < 20; ++n) {
        IVector q(7), theta(6);
        for (int j = 0; j < 7; ++j) q(j) = Interval(angle(rng));
        for (int j = 0; j < 6; ++j) theta(j) = q(j + 1);
        SpatialFourBarClosure closure;
        closure.beta = q(0);
        const IVector expected = closure(theta);
        IVector g;
        model.constraint(Interval(0.0), q, g);
        REQUIRE(g.size() == 6);
        for (int k = 0; k < 6; ++k) {
            INFO("configuration " << n << ", condition " << k << ": " << g(k) << " against " << expected(k));
            CHECK(intersect(g(k), expected(k)).has_value());
            CHECK(width(g(k)) <= 1e-13);
        }
        Eigen::VectorXd qd(7);
        for (int j = 0; j < 7; ++j) qd(j) = mid(q(j));
        Eigen::MatrixXd M;
        model.mass_matrix(qd, M);
        CHECK((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-14);
        CHECK(Eigen::LLT<Eigen::MatrixXd>(M).info() == Eigen::Success);
    }
    Eigen::MatrixXd G;
    const Eigen::VectorXd reference = Eigen::VectorXd::Zero(7);
    model.constraint_jacobian(0.0, reference, G);
    CHECK(Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(G).rank() == 6);
}
