// Tangled from lit/closedloop.nw by notangle; do not edit: edit lit/closedloop.nw and run make tangle.
#line 1770 "lit/closedloop.nw"
// verimob/models/spatial_four_bar.hpp — the spatial four-bar of the paper's Fig. 11 (lit/closedloop.nw).
#pragma once
#include "verimob/closed_loop.hpp"
#include "verimob/mobile_names.hpp"

namespace verimob {
// <<Hold the data of the spatial four-bar>>
#line 1681 "lit/closedloop.nw"
struct SpatialFourBarParams {
    Interval crank{"0.3"}, coupler_a{"0.5"}, coupler_b{"0.5"}, rocker{"0.6"};
    Interval pivot_x{"1.3"}, pivot_z{"-0.6"};
    Interval m_link1{"0.2"}, m_coupler{"0.5"}, m_link2{"0.4"};
    Interval g{"9.81"};
    NonlinearMethod method = NonlinearMethod::Krawczyk;
};
// <<Make the chord group of the spatial four-bar>>
#line 1746 "lit/closedloop.nw"
template <class t> struct SpatialFourBarParts;
template <class t> TMoChordList<t> spatial_four_bar_chords(const SpatialFourBarParts<t>& e) {
    TMoChord3DPosition<t> pos(e.K7, e.K10);
    TMoChordPlanePlane<t> xy(e.K7, e.K10, xAxis, yAxis), xz(e.K7, e.K10, xAxis, zAxis), yz(e.K7, e.K10, yAxis, zAxis);
    TMoChordList<t> core;
    core << pos << xy << xz << yz;
    return core;
}
// <<Build the spatial four-bar of Fig. 11>>
#line 1691 "lit/closedloop.nw"
template <class t> struct SpatialFourBarParts {    // the elements of Fig. 11, alive while a builder runs
    TMoFrame<t>&K0, &K7, &K10;
    TMoAngularVariable<t>&beta, &th2, &th3, &th4, &th5, &th6, &th7;
    TMoElementaryJoint<t>&R1, &R2;
    TMoRigidLink<t>&link_1, &base, &coupler_a, &link_2, &coupler_b;
    TMoSphericalJoint<t>& S1;
    TMoDoubleRevoluteJoint<t>& R3R4;
    TMoMassElement<t>&body1, &body_a, &body_b, &body2;
};
template <class t, class Assemble> auto with_spatial_four_bar_parts(const SpatialFourBarParams& p, Assemble assemble) {
    const auto c = [](const Interval& v) { return param_cast<t>(v); };
    const auto vec = [&](const Interval& x, const Interval& y, const Interval& z) { return TMoVector<t>(c(x), c(y), c(z)); };
    const auto diag = [&](const char* a, const char* b, const char* d) {
        TMoMatrix<t> I = TMoMatrix<t>::Constant(c(0.0));
        I(0, 0) = c(Interval(a)); I(1, 1) = c(Interval(b)); I(2, 2) = c(Interval(d));
        return I;
    };
    TMoFrame<t> K0("K0"), K1("K1"), K2("K2"), K3("K3"), K7("K7"), KB("KB"), K4("K4"), K5("K5"), K8("K8"), K10("K10");
    TMoAngularVariable<t> beta("beta"), th2("theta2"), th3("theta3"), th4("theta4"), th5("theta5"), th6("theta6"),
        th7("theta7");
    TMoElementaryJoint<t> R1(K0, K1, beta, zAxis), R2(KB, K4, th2, yAxis);
    TMoRigidLink<t> link_1(K1, K2, vec(p.crank, 0.0, 0.0)), base(K0, KB, vec(p.pivot_x, 0.0, p.pivot_z));
    TMoRigidLink<t> coupler_a(K3, K7, vec(p.coupler_a, 0.0, 0.0)), link_2(K4, K5, vec(0.0, 0.0, p.rocker));
    TMoRigidLink<t> coupler_b(K8, K10, vec(-p.coupler_b, 0.0, 0.0));
    TMoSphericalJoint<t> S1(K2, K3, th5, th6, th7);
    TMoDoubleRevoluteJoint<t> R3R4(K5, K8, th3, yAxis, th4, zAxis);
    TMoMassElement<t> body1(K1, c(p.m_link1), vec(p.crank / 2.0, 0.0, 0.0), diag("1e-5", "1.5e-3", "1.5e-3"));
    TMoMassElement<t> body_a(K3, c(p.m_coupler), vec(p.coupler_a / 2.0, 0.0, 0.0), diag("1e-4", "0.01", "0.01"));
    TMoMassElement<t> body_b(K8, c(p.m_coupler), vec(-p.coupler_b / 2.0, 0.0, 0.0), diag("1e-4", "0.01", "0.01"));
    TMoMassElement<t> body2(K4, c(p.m_link2), vec(0.0, 0.0, p.rocker / 2.0), diag("0.012", "0.012", "1e-4"));
    return assemble(SpatialFourBarParts<t>{K0, K7, K10, beta, th2, th3, th4, th5, th6, th7, R1, R2, link_1, base,
                                           coupler_a, link_2, coupler_b, S1, R3R4, body1, body_a, body_b, body2});
}
template <class t> TMoMechanicalSystem<t> spatial_four_bar(const SpatialFourBarParams& p, bool closed = true) {
    return with_spatial_four_bar_parts<t>(p, [&](SpatialFourBarParts<t> e) {
        TMoMapChain<t> dChain;
        dChain << e.S1 << e.coupler_a << e.R2 << e.link_2 << e.R3R4 << e.coupler_b;
        TMoVariableList<t> q;
        q << e.beta;
        TMoMapChain<t> chain;
        chain << e.R1 << e.link_1 << e.body1 << e.base;
        
// <<Close the spatial four-bar with the paper's chord group, or leave it open>>
#line 1757 "lit/closedloop.nw"
if (closed) {
    TMoChordList<t> core = spatial_four_bar_chords(e);
    TMoVariableList<t> dependents;
    dependents << e.th2 << e.th3 << e.th4 << e.th5 << e.th6 << e.th7;
    TMoImplicitConstraintSolver<t> solver(core, dependents, dChain, {}, p.method, "core");
    chain << solver;
} else {
    chain << dChain;
    q << e.th2 << e.th3 << e.th4 << e.th5 << e.th6 << e.th7;
}
#line 1733 "lit/closedloop.nw"
        chain << e.body_a << e.body2 << e.body_b;
        return TMoMechanicalSystem<t>(q, chain, e.K0, zAxis, param_cast<t>(p.g));
    });
}
// <<Measure the closure of the open spatial four-bar>>
#line 1789 "lit/closedloop.nw"
struct SpatialFourBarClosure {
    SpatialFourBarParams params{};
    Interval beta{"0.5"};
    template <class U> VectorX<U> operator()(const VectorX<U>& theta) const {
        const TMoMechanicalSystem<U> S = spatial_four_bar<U>(params, false);
        VectorX<U> q(7), zero(7);
        q(0) = param_cast<U>(beta);
        for (int i = 0; i < 6; ++i) q(i + 1) = theta(i);
        for (int i = 0; i < 7; ++i) zero(i) = U(0.0);
        const Workspace<U> ws = S.kinematics(q, zero, zero);
        const BaseMotion<U> A(ws[S.frame_named("K7")]), B(ws[S.frame_named("K10")]);
        const Vector3<U> d = mul_transposed(A.R, sub3(B.r, A.r));
        const auto axis = [](const BaseMotion<U>& K, int k) { return Vector3<U>(K.R.col(k)); };
        VectorX<U> g(6);
        g << d(0), d(1), d(2), dot(axis(A, 0), axis(B, 1)), dot(axis(A, 0), axis(B, 2)), dot(axis(A, 1), axis(B, 2));
        return g;
    }
};
#line 1780 "lit/closedloop.nw"
}  // namespace verimob
