// Tangled from lit/guide.nw by notangle; do not edit: edit lit/guide.nw and run make tangle.
#line 281 "lit/guide.nw"
#include <catch2/catch.hpp>
#include <random>
#include "../../examples/guide_cart_pendulum.hpp"
using namespace verimob;
using namespace verimob::guide;

namespace {
// <<Write the cart--pendulum in closed form>>
#line 193 "lit/guide.nw"
template <class S> struct ClosedForm {
    S M11, M12, M22, Q1, Q2;
};
template <class S> ClosedForm<S> closed_form(const S& s, const S& th, const S& sd, const S& thd, const S& mc,
                                             const S& mp, const S& L, const S& k, const S& d, const S& g) {
    using std::sin; using std::cos;
    const S c = cos(th), sn = sin(th);
    return {mc + mp, mp * L * c, mp * L * L, mp * L * sn * thd * thd - k * s - d * sd, -(mp * g * L * sn)};
}
#line 289 "lit/guide.nw"
}  // namespace

TEST_CASE("the cart-pendulum chain agrees with Lagrange's equations", "[guide]") {
    
// <<Compare the chain with the closed form at random states>>
#line 209 "lit/guide.nw"
const CartPendulumModel model;
const auto& S = model.model<double>().system;
std::mt19937_64 rng(2026);
std::uniform_real_distribution<double> pos(-0.8, 0.8), angle(-3.0, 3.0), rate(-4.0, 4.0);
for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(2), qd(2);
    q << pos(rng), angle(rng);
    qd << rate(rng), rate(rng);
    Eigen::MatrixXd M; Eigen::VectorXd Q;
    S.equations(q, qd, 0.0, M, Q);
    const auto r = closed_form(q(0), q(1), qd(0), qd(1), 2.0, 0.5, 0.5, 20.0, 0.4, 9.81);
    INFO("q = " << q.transpose() << ", qd = " << qd.transpose());
    CHECK(M(0, 0) == Approx(r.M11).epsilon(1e-13));
    CHECK(M(0, 1) == Approx(r.M12).epsilon(1e-13).margin(1e-14));
    CHECK(M(1, 0) == Approx(r.M12).epsilon(1e-13).margin(1e-14));
    CHECK(M(1, 1) == Approx(r.M22).epsilon(1e-13));
    CHECK(Q(0) == Approx(r.Q1).epsilon(1e-12).margin(1e-12));
    CHECK(Q(1) == Approx(r.Q2).epsilon(1e-12).margin(1e-12));
}
#line 293 "lit/guide.nw"
}
TEST_CASE("the cart-pendulum loses energy only through its damper", "[guide]") {
    
// <<Check the power balance of the right-hand side>>
#line 238 "lit/guide.nw"
const CartPendulumModel model;
std::mt19937_64 rng(1788);
std::uniform_real_distribution<double> pos(-0.8, 0.8), angle(-3.0, 3.0), rate(-4.0, 4.0);
const double mc = 2.0, mp = 0.5, L = 0.5, k = 20.0, d = 0.4, g = 9.81;
for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd x(4);
    x << pos(rng), angle(rng), rate(rng), rate(rng);
    const Eigen::VectorXd f = model(x, 0.0);
    const double s = x(0), th = x(1), sd = x(2), thd = x(3);
    Eigen::VectorXd grad(4);
    grad << k * s, -mp * L * std::sin(th) * sd * thd + mp * g * L * std::sin(th),
        (mc + mp) * sd + mp * L * std::cos(th) * thd, mp * L * std::cos(th) * sd + mp * L * L * thd;
    INFO("x = " << x.transpose());
    CHECK(grad.dot(f) == Approx(-d * sd * sd).epsilon(1e-11).margin(1e-11));
}
#line 296 "lit/guide.nw"
}
TEST_CASE("the cart-pendulum in intervals encloses the closed form", "[guide]") {
    
// <<Check that the interval chain encloses the closed form>>
#line 261 "lit/guide.nw"
const CartPendulumModel model;
IVector box = wide_box();
box(0) = Interval("[0.05, 0.15]");
const IVector fi = model(box, Interval(0.0));
for (int corner = 0; corner < 5; ++corner) {
    Eigen::VectorXd x = mid(box);
    if (corner > 0) {
        x(1) = corner & 1 ? box(1).lower() : box(1).upper();
        x(0) = corner & 2 ? box(0).lower() : box(0).upper();
    }
    const auto r = closed_form(x(0), x(1), x(2), x(3), 2.0, 0.5, 0.5, 20.0, 0.4, 9.81);
    const double det = r.M11 * r.M22 - r.M12 * r.M12;
    const double sdd = (r.M22 * r.Q1 - r.M12 * r.Q2) / det, thdd = (r.M11 * r.Q2 - r.M12 * r.Q1) / det;
    INFO("corner " << corner);
    CHECK(contains(fi(2), sdd));
    CHECK(contains(fi(3), thdd));
}
#line 299 "lit/guide.nw"
}
