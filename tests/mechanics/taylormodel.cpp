// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 3906 "lit/mechanics.nw"
#include "verimob/taylor_model.hpp"
#include "verimob/models/double_pendulum.hpp"
#include "../support/prelude.hpp"
#include "../support/ode_reference.hpp"

// <<Test Taylor models as the scalar of transmission elements>>
#line 3875 "lit/mechanics.nw"
TEST_CASE("transmission elements run on Taylor models and enclose the 200-bit formula", "[mechanics][taylormodel]") {
    static_assert(Scalar<TaylorModel>);
    const Vector3<TaylorModel> e(TaylorModel::variable(4, 1, 0), TaylorModel(1.0), TaylorModel(0.0));
    CHECK(contains(e.dot(e).range(), 1.5));
    const ModelFamily<DoublePendulum, DoublePendulumParams> model;
    const Interval psi1 = 3.0 * pi_interval() / 4.0 * Interval("[0.99, 1.01]");
    VectorX<TaylorModel> x(4);
    x << TaylorModel::variable(8, 1, 0, psi1), TaylorModel(-11.0 * pi_interval() / 20.0),
         TaylorModel(0.43_iv), TaylorModel(0.67_iv);
    const VectorX<TaylorModel> dx = model(x, TaylorModel(0.0));
    const IVector di = model(IVector(x.unaryExpr([](const TaylorModel& v) { return v.range(); })), Interval(0.0));
    for (double s : {-1.0, -0.5, 0.0, 0.3, 1.0}) {
        const Big p = Big(mid(psi1)) + Big(rad(psi1)) * Big(s);
        const auto ref = verimob::test::double_pendulum_big(
            {p, Big(mid(-11.0 * pi_interval() / 20.0)), Big(mid(0.43_iv)), Big(mid(0.67_iv))});
        for (int c = 0; c < 4; ++c) {
            const Interval v = evaluate(dx(c), {Interval(s)});
            INFO("component " << c << " at s = " << s << ": " << v);
            CHECK(verimob::test::inside(ref[static_cast<std::size_t>(c)], v.lower(), v.upper()));
        }
    }
    CHECK(width(bound_ldb(dx(2))) < width(di(2)));
}
