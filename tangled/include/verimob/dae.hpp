// Tangled from lit/dae.nw by notangle; do not edit: edit lit/dae.nw and run make tangle.
#line 136 "lit/dae.nw"
// verimob/dae.hpp — a DAE as residual code in any arithmetic: the Dae concept, point jets,
// residuals and system Jacobians at a point, the second-order mechanical form (lit/dae.nw).
#pragma once
#include <cmath>
#include <concepts>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "verimob/ad.hpp"
#include "verimob/linalg.hpp"

namespace verimob {
// <<Declare the error of a DAE>>
#line 171 "lit/dae.nw"
class DaeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};
// <<Define the accessor of a jet at a point>>
#line 184 "lit/dae.nw"
template <class S> class PointJet {
public:
    PointJet() = default;
    explicit PointJet(std::vector<std::vector<S>> v) : v_(std::move(v)) {}
    S operator()(int j, int r = 0) const {
        if (j < 0 || j >= size())
            throw DaeError("verimob::PointJet: variable " + std::to_string(j) + " requested; the jet holds " +
                           std::to_string(size()) + " variables");
        const std::vector<S>& vj = v_[static_cast<std::size_t>(j)];
        if (r < 0 || r >= static_cast<int>(vj.size()))
            throw DaeError("verimob::PointJet: derivative " + std::to_string(r) + " of variable " +
                           std::to_string(j) + " requested; the jet holds its orders 0.." +
                           std::to_string(static_cast<int>(vj.size()) - 1));
        return vj[static_cast<std::size_t>(r)];
    }
    int size() const { return static_cast<int>(v_.size()); }
    std::vector<std::vector<S>>& values() { return v_; }
    const std::vector<std::vector<S>>& values() const { return v_; }
private:
    std::vector<std::vector<S>> v_;
};
// <<Define the concept of a DAE>>
#line 212 "lit/dae.nw"
template <class D>
concept Dae = requires(const D& d, const double& t, const PointJet<double>& x, std::vector<double>& f) {
    { d.size() } -> std::convertible_to<int>;
    { d.name() } -> std::convertible_to<std::string>;
    { d.variable_names() } -> std::convertible_to<std::vector<std::string>>;
    d.residual(t, x, f);
};
// <<Evaluate the residual of a DAE at a point>>
#line 228 "lit/dae.nw"
template <Dae D> void check_dae_size(const D& dae, const char* who) {
    const int n = dae.size();
    if (n < 1) throw DaeError(std::string(who) + ": DAE '" + dae.name() + "' has " + std::to_string(n) + " equations");
    if (static_cast<int>(dae.variable_names().size()) != n)
        throw DaeError(std::string(who) + ": DAE '" + dae.name() + "' has " + std::to_string(n) + " equations but " +
                       std::to_string(dae.variable_names().size()) + " variable names");
}
template <Dae D> std::vector<double> evaluate_residual(const D& dae, double t, const PointJet<double>& x) {
    check_dae_size(dae, "verimob::evaluate_residual");
    const int n = dae.size();
    if (x.size() != n)
        throw DaeError("verimob::evaluate_residual: DAE '" + dae.name() + "' has " + std::to_string(n) +
                       " unknowns, the jet " + std::to_string(x.size()));
    std::vector<double> f(static_cast<std::size_t>(n), std::numeric_limits<double>::quiet_NaN());
    try {
        dae.residual(t, x, f);
    } catch (const std::exception& e) {
        throw DaeError("verimob::evaluate_residual: the residual of DAE '" + dae.name() + "' failed at t = " +
                       detail::decimal(t) + ": " + e.what());
    }
    if (static_cast<int>(f.size()) != n)
        throw DaeError("verimob::evaluate_residual: the residual of DAE '" + dae.name() + "' resized f to " +
                       std::to_string(f.size()) + " entries");
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(f[static_cast<std::size_t>(i)]))
            throw DaeError("verimob::evaluate_residual: equation " + std::to_string(i) + " of DAE '" + dae.name() +
                           "' is not finite at t = " + detail::decimal(t) +
                           " (NaN, infinite, or not written by the residual)");
    return f;
}
// <<Hold the offsets of a DAE>>
#line 270 "lit/dae.nw"
struct DaeOffsets {
    std::vector<int> c, d;     // equation i is differentiated c_i times; x_j is needed to order d_j
};
// <<Compute the system Jacobian at a point>>
#line 292 "lit/dae.nw"
template <Dae D>
Eigen::MatrixXd system_jacobian(const D& dae, double t, const PointJet<double>& x, const DaeOffsets& o) {
    check_dae_size(dae, "verimob::system_jacobian");
    const int n = dae.size();
    if (x.size() != n || static_cast<int>(o.c.size()) != n || static_cast<int>(o.d.size()) != n)
        throw DaeError("verimob::system_jacobian: DAE '" + dae.name() + "' has " + std::to_string(n) +
                       " unknowns; the jet holds " + std::to_string(x.size()) + ", the offsets " +
                       std::to_string(o.c.size()) + " and " + std::to_string(o.d.size()));
    
// <<Number the directions of the system Jacobian>>
#line 313 "lit/dae.nw"
std::map<std::pair<int, int>, int> direction;                 // (j, r) -> direction
for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
        const int r = o.d[j] - o.c[i];
        if (r >= 0) direction.emplace(std::make_pair(j, r), 0);
    }
int dirs = 0;
for (auto& [key, k] : direction) k = dirs++;
#line 301 "lit/dae.nw"
    
// <<Seed a jet of gradient variables and evaluate the residual>>
#line 324 "lit/dae.nw"
std::vector<std::vector<F<double>>> seeded(static_cast<std::size_t>(n));
for (int j = 0; j < n; ++j) {
    if (static_cast<int>(x.values()[static_cast<std::size_t>(j)].size()) < o.d[j] + 1)
        throw DaeError("verimob::system_jacobian: the jet holds variable " + std::to_string(j) + " to order " +
                       std::to_string(static_cast<int>(x.values()[static_cast<std::size_t>(j)].size()) - 1) +
                       ", its offset d = " + std::to_string(o.d[j]) + " needs it to that order");
    for (double v : x.values()[static_cast<std::size_t>(j)]) seeded[static_cast<std::size_t>(j)].emplace_back(v);
}
for (const auto& [key, k] : direction)
    seeded[static_cast<std::size_t>(key.first)][static_cast<std::size_t>(key.second)].diff(k, dirs);
std::vector<F<double>> f(static_cast<std::size_t>(n));
try {
    dae.residual(F<double>(t), PointJet<F<double>>(std::move(seeded)), f);
} catch (const std::exception& e) {
    throw DaeError("verimob::system_jacobian: the residual of DAE '" + dae.name() + "' failed at t = " +
                   detail::decimal(t) + ": " + e.what());
}
#line 302 "lit/dae.nw"
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const auto it = direction.find({j, o.d[j] - o.c[i]});
            if (it != direction.end()) J(i, j) = f[static_cast<std::size_t>(i)].d(it->second);
        }
    return J;
}
// <<Define the concept of a mechanical DAE>>
#line 365 "lit/dae.nw"
template <class M>
concept MechanicalDae = requires(const M& m, const double& t, const VectorX<double>& q, VectorX<double>& v,
                                 MatrixX<double>& A) {
    { m.positions() } -> std::convertible_to<int>;
    { m.constraints() } -> std::convertible_to<int>;
    { m.name() } -> std::convertible_to<std::string>;
    { m.position_names() } -> std::convertible_to<std::vector<std::string>>;
    m.mass_matrix(q, A);
    m.forces(t, q, q, v);
    m.constraint(t, q, v);
    m.constraint_jacobian(t, q, A);
};
// <<Write a mechanical DAE as residual code>>
#line 380 "lit/dae.nw"
template <MechanicalDae M> class MechanicalDaeResidual {
public:
    explicit MechanicalDaeResidual(M m) : m_(std::move(m)) {}
    const M& mechanical() const { return m_; }
    int size() const { return m_.positions() + m_.constraints(); }
    std::string name() const { return m_.name(); }
    std::vector<std::string> variable_names() const {
        std::vector<std::string> names = m_.position_names();
        for (int k = 0; k < m_.constraints(); ++k) names.push_back("lambda" + std::to_string(k + 1));
        return names;
    }
    template <class S, class X> void residual(const S& t, const X& x, std::vector<S>& f) const {
        const int nq = m_.positions(), nc = m_.constraints();
        VectorX<S> q(nq), v(nq), a(nq), lambda(nc), forces, g;
        for (int j = 0; j < nq; ++j) { q(j) = x(j, 0); v(j) = x(j, 1); a(j) = x(j, 2); }
        for (int k = 0; k < nc; ++k) lambda(k) = x(nq + k, 0);
        MatrixX<S> Mq, G;
        m_.mass_matrix(q, Mq);
        m_.forces(t, q, v, forces);
        m_.constraint(t, q, g);
        m_.constraint_jacobian(t, q, G);
        for (int i = 0; i < nq; ++i) {
            S r = -forces(i);
            for (int j = 0; j < nq; ++j) r += Mq(i, j) * a(j);
            for (int k = 0; k < nc; ++k) r += G(k, i) * lambda(k);
            f[static_cast<std::size_t>(i)] = r;
        }
        for (int k = 0; k < nc; ++k) f[static_cast<std::size_t>(nq + k)] = g(k);
    }
private:
    M m_;
};
// <<Declare the stabilisation of the underlying ODE>>
#line 625 "lit/dae.nw"
struct ConstraintStabilisation {                  // g'' + damping g' + stiffness g = 0
    double damping = 0.0, stiffness = 0.0;        // zero: the plain underlying ODE, g'' = 0
    static ConstraintStabilisation critical(double alpha) { return {2 * alpha, alpha * alpha}; }
    bool active() const { return damping != 0.0 || stiffness != 0.0; }
};
inline ConstraintStabilisation check_stabilisation(const ConstraintStabilisation& s) {
    if (!(std::isfinite(s.damping) && s.damping >= 0.0 && std::isfinite(s.stiffness) && s.stiffness >= 0.0))
        throw DaeError("verimob::UnderlyingOde: the stabilisation needs finite damping and stiffness >= 0, got " +
                       detail::decimal(s.damping) + " and " + detail::decimal(s.stiffness));
    return s;
}
// <<Define the underlying ODE of a mechanical DAE>>
#line 528 "lit/dae.nw"
template <MechanicalDae Model> class UnderlyingOde {
public:
    explicit UnderlyingOde(Model m, ConstraintStabilisation s = {}) : m_(std::move(m)), s_(check_stabilisation(s)) {}
    const Model& mechanical() const { return m_; }
    const ConstraintStabilisation& stabilisation() const { return s_; }
    int size() const { return 2 * m_.positions(); }
    std::vector<std::string> names() const {            // q, then the velocities q_dot
        std::vector<std::string> n = m_.position_names();
        for (int i = 0; i < m_.positions(); ++i) n.push_back(n[static_cast<std::size_t>(i)] + "_dot");
        return n;
    }
    template <class U> VectorX<U> operator()(const VectorX<U>& x, const U& t) const {
        VectorX<U> a, lambda, dx(size());
        accelerations(x, t, a, lambda);
        dx << x.tail(m_.positions()), a;
        return dx;
    }
    template <class U> VectorX<U> multipliers(const VectorX<U>& x, const U& t) const {
        VectorX<U> a, lambda;
        accelerations(x, t, a, lambda);
        return lambda;
    }
    
// <<Evaluate the invariants of the underlying ODE>>
#line 565 "lit/dae.nw"
template <class U> VectorX<U> invariants(const VectorX<U>& x, const U& t) const {   // (g, g_dot)
    check_state(x);
    const int nq = m_.positions(), nc = m_.constraints();
    VectorX<F<F<U>>> g;
    jet_of_constraint(t, VectorX<U>(x.head(nq)), VectorX<U>(x.tail(nq)), g);
    VectorX<U> r(2 * nc);
    for (int k = 0; k < nc; ++k) {
        r(k) = g(k).x().x();
        r(nc + k) = g(k).x().d(0);
    }
    return r;
}
#line 551 "lit/dae.nw"
    
// <<Solve the augmented system for accelerations and multipliers>>
#line 490 "lit/dae.nw"
template <class U>
void accelerations(const VectorX<U>& x, const U& t, VectorX<U>& a, VectorX<U>& lambda) const {
    const int nq = m_.positions(), nc = m_.constraints();
    check_state(x);
    const VectorX<U> q = x.head(nq), v = x.tail(nq);
    MatrixX<U> mass, G;
    VectorX<U> f;
    VectorX<F<F<U>>> g;
    m_.mass_matrix(q, mass);
    m_.forces(t, q, v, f);
    m_.constraint_jacobian(t, q, G);
    jet_of_constraint(t, q, v, g);
    MatrixX<U> K = MatrixX<U>::Zero(nq + nc, nq + nc);
    VectorX<U> b(nq + nc);
    K.topLeftCorner(nq, nq) = mass;
    K.topRightCorner(nq, nc) = G.transpose();
    K.bottomLeftCorner(nc, nq) = G;
    b.head(nq) = f;
    for (int k = 0; k < nc; ++k) b(nq + k) = -g(k).d(0).d(0);          // -gamma
    
// <<Add the stabilisation terms to the constraint rows>>
#line 642 "lit/dae.nw"
if (s_.active())
    for (int k = 0; k < nc; ++k) b(nq + k) -= U(s_.damping) * g(k).x().d(0) + U(s_.stiffness) * g(k).x().x();
#line 510 "lit/dae.nw"
    VectorX<U> y;
    try {
        y = solve_preconditioned(K, b, "verimob::UnderlyingOde", "system matrix [M G^T; G 0]");
    } catch (const LinearSystemError& e) {
        throw DaeError("verimob::UnderlyingOde: '" + m_.name() + "' at t = " + detail::decimal(midpoint_value(t)) +
                       ": " + e.what() + " (G loses rank or M is not positive definite)");
    }
    a = y.head(nq);
    lambda = y.tail(nc);
}
#line 552 "lit/dae.nw"
private:
    
// <<Seed the constraint along the velocity twice>>
#line 459 "lit/dae.nw"
template <class U>
void jet_of_constraint(const U& t, const VectorX<U>& q, const VectorX<U>& v, VectorX<F<F<U>>>& g) const {
    using D = F<U>;
    using DD = F<D>;
    const auto seeded = [](const U& value, const U& rate) {
        D inner(value);
        inner.diff(0, 1);
        inner.partial(0) = rate;                       // s2: value + s2 * rate
        DD outer(inner);
        outer.diff(0, 1);
        outer.partial(0) = D(rate);                    // s1: + s1 * rate, no s2 part
        return outer;
    };
    VectorX<DD> qq(q.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) qq(i) = seeded(q(i), v(i));
    m_.constraint(seeded(t, U(1.0)), qq, g);
    if (g.size() != m_.constraints())
        throw DaeError("verimob::UnderlyingOde: the constraint of '" + m_.name() + "' returned " +
                       std::to_string(g.size()) + " values, it declares " + std::to_string(m_.constraints()));
}
#line 554 "lit/dae.nw"
    template <class U> void check_state(const VectorX<U>& x) const {
        if (x.size() != size())
            throw DaeError("verimob::UnderlyingOde: the state of '" + m_.name() + "' has " +
                           std::to_string(x.size()) + " entries, expected 2 x " + std::to_string(m_.positions()));
    }
    Model m_;
    ConstraintStabilisation s_;
};
// <<Hold the published values of a test-set problem>>
#line 654 "lit/dae.nw"
struct TestSetValues {
    double t_end = 0.0;
    Eigen::VectorXd q0, v0, a0, lambda0;         // consistent initial values
    Eigen::VectorXd q, v, lambda;                // the reference solution at t_end
};
#line 163 "lit/dae.nw"
}  // namespace verimob
