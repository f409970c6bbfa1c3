// Tangled from lit/closedloop.nw by notangle; do not edit: edit lit/closedloop.nw and run make tangle.
#line 2686 "lit/closedloop.nw"
#include "../support/prelude.hpp"
#include "verimob/models/four_bar.hpp"

// <<Build a four-bar with one thing wrong>>
#line 2695 "lit/closedloop.nw"
enum class Wrong { nothing, no_length, first_joint, point_b, foreign_frame, listed };
inline MechanicalSystem<double> four_bar_with(Wrong wrong, double coupler = 1.2) {
    MoFrame K0("K0"), K1("K1"), K2("K2"), K3("K3"), K4("K4"), K5("K5"), elsewhere("elsewhere");
    MoAngularVariable phi1("phi1"), phi2("phi2");
    MoElementaryJoint R1(K0, K1, phi1, xAxis), R2(K3, K4, phi2, xAxis);
    MoRigidLink rod1(K1, K2, MoVector(0, 0, -1)), rod2(K4, K5, MoVector(0, 0, -1));
    MoRigidLink offset(K0, K3, MoVector(0, 1, 0));
    MoMapChain dependent;
    if (wrong == Wrong::first_joint) dependent << rod2;
    else dependent << R2 << rod2;
    MoLinearVariable gap("gap");
    MoChordPointPointQuadratic chord(wrong == Wrong::foreign_frame ? elsewhere : K2,
                                     wrong == Wrong::point_b ? K3 : K5, gap, dependent);
    if (wrong != Wrong::no_length) chord.closes_at(coupler);
    MoExplicitConstraintSolver solver(chord, phi2, "solver", -1);
    MoMassElement Tip1(K2, 1), Tip2(K5, 1);
    MoMapChain chain;
    chain << R1 << rod1 << Tip1 << offset << solver << Tip2;
    MoVariableList q;
    q << phi1;
    if (wrong == Wrong::listed) q << phi2;
    return MoMechanicalSystem(q, chain, K0, zAxis);
}
// <<Test the messages for a badly cut loop>>
#line 2721 "lit/closedloop.nw"
TEST_CASE("a badly cut loop is refused with a message naming what is wrong", "[closedloop][errors]") {
    CHECK_NOTHROW(four_bar_with(Wrong::nothing));
    CHECK_THROWS_WITH(four_bar_with(Wrong::no_length), Contains("closes_at"));
    CHECK_THROWS_WITH(four_bar_with(Wrong::first_joint), Contains("must begin with the revolute joint that drives"));
    CHECK_THROWS_WITH(four_bar_with(Wrong::point_b), Contains("is not driven by the dependent chain"));
    CHECK_THROWS_WITH(four_bar_with(Wrong::foreign_frame),
                      Contains("explicit constraint solver 'solver'") && Contains("frame 'elsewhere'"));
    CHECK_THROWS_WITH(four_bar_with(Wrong::listed), Contains("solves from a loop closure"));
    CHECK_THROWS_WITH(MoChordPointPointQuadratic(MoFrame(), MoFrame(), MoLinearVariable(), MoMapChain()).closes_at(0.0),
                      Contains("certainly positive"));
}
// <<Test the messages for a loop that cannot close or is at a dead centre>>
#line 2735 "lit/closedloop.nw"
TEST_CASE("an open loop and a dead centre are refused, in double and in intervals", "[closedloop][errors]") {
    Eigen::VectorXd q(1), qd(1);
    q << 0.523686971267079; qd << 0.0;
    CHECK_THROWS_WITH(four_bar_with(Wrong::nothing, 2.5).mass_matrix(q), Contains("cannot close"));
    FourBarParams p;
    p.coupler = Interval(2.0);
    const FourBarModel model(p);
    IVector qi(1);
    qi << pi_interval() / 6.0;
    CHECK_THROWS_WITH(model.mass_matrix<Interval>(qi), Contains("dead centre"));
    qi << Interval("[0.5, 0.55]");
    CHECK_THROWS_WITH(model.mass_matrix<Interval>(qi), Contains("dead centre"));
}
