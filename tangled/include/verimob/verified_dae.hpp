// Tangled from lit/verifieddae.nw by notangle; do not edit: edit lit/verifieddae.nw and run make tangle.
#line 32 "lit/verifieddae.nw"
// verimob/verified_dae.hpp — a verified DAE solver: verified consistent initial values (the constraint
// system in interval Taylor arithmetic, Krawczyk's proof) and the verified integrator of mechanical DAEs
// (the underlying ODE by Lohner's method, contracted onto the manifold at the outputs) (lit/verifieddae.nw).
#pragma once
#include <algorithm>
#include <cmath>
#include <ctime>
#include <exception>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/QR>

#include "verimob/ad.hpp"
#include "verimob/dae.hpp"
#include "verimob/dae_structure.hpp"
#include "verimob/daets.hpp"
#include "verimob/lohner.hpp"
#include "verimob/nonlinear.hpp"
#include "verimob/tm_ivp.hpp"

namespace verimob {
// <<Declare the result of a verified consistent point>>
#line 258 "lit/verifieddae.nw"
enum class ConsistencyStatus { Proved, NoConsistentPoint, Undecided };
inline const char* to_string(ConsistencyStatus s) {
    switch (s) {
        case ConsistencyStatus::Proved: return "unique consistent point proved";
        case ConsistencyStatus::NoConsistentPoint: return "no consistent point";
        case ConsistencyStatus::Undecided: return "undecided";
    }
    return "?";
}
enum class ComponentRole { Given, Held, Determined };
struct VerifiedConsistentPoint {
    ConsistencyStatus status = ConsistencyStatus::Undecided;
    double t = 0.0;
    std::vector<std::vector<Interval>> x;              // x[j][q] encloses x_j^(q), q = 0..d_j
    std::vector<std::vector<ComponentRole>> role;      // how x_j^(q) was treated
    PointJet<double> floating;                         // the floating-point point the proof started from
    ZeroProof proof;                                   // Krawczyk's result on the determined components
    int equation = -1, derivative = -1;                // the equation f_i^(m) a failure names, if known
    std::string message;
    bool proved() const { return status == ConsistencyStatus::Proved; }
    const Interval& operator()(int j, int q = 0) const { return x.at(std::size_t(j)).at(std::size_t(q)); }
    double max_width() const {
        double w = 0.0;
        for (const auto& xj : x)
            for (const Interval& v : xj) w = std::max(w, width(v));
        return w;
    }
};
// <<Declare the options of the verified consistent initialisation>>
#line 289 "lit/verifieddae.nw"
struct ConsistencyOptions {
    NonlinearOptions nonlinear{};      // Krawczyk and epsilon-inflation (Chapter nonlinear)
    DaetsSettings daets{};             // the floating-point consistent point (Chapter daets)
    double pivot_threshold = 1e-10;    // relative pivot threshold of the column-pivoted QR
};
#line 60 "lit/verifieddae.nw"
namespace verified_dae_detail {
// <<Name the equations and the components of the constraint system>>
#line 235 "lit/verifieddae.nw"
struct Equation { int i = 0, m = 0; };            // f_i^(m) = 0
struct Component { int j = 0, q = 0; };           // x_j^(q)
struct Layout {
    DaeOffsets o;
    int max_c = 0;
    std::vector<Equation> square, checked;        // solved by Krawczyk; left over and checked
    std::vector<Component> determined;            // the unknowns z of the square system, by stage
    std::vector<std::vector<ComponentRole>> role;          // role[j][q], q = 0..d_j
    std::vector<std::vector<int>> direction;               // index in determined, or -1
};
inline std::string equation_name(const Equation& e) {
    return "equation " + std::to_string(e.i) + " differentiated " + std::to_string(e.m) + " times";
}
inline std::string component_name(const std::vector<std::string>& names, const Component& c) {
    return names[std::size_t(c.j)] + (c.q == 0 ? "" : "^(" + std::to_string(c.q) + ")");
}
inline double factorial(int m) { return daets_detail::factorial(m); }
// <<Hand out interval Taylor series of the components with their gradients>>
#line 303 "lit/verifieddae.nw"
using TaylorGradient = T<F<Interval>>;
struct SeriesInputs {
    TaylorTape<F<Interval>>* tape;
    const Layout* layout;
    const std::vector<std::vector<Interval>>* jet;     // jet[j][q], q = 0..d_j
    bool gradient;                                     // seed the determined components
    const std::vector<std::string>* names;
    std::vector<std::vector<TaylorGradient>> made;
    std::vector<std::vector<char>> is_made;
    TaylorGradient get(int j, int r) {
        const int n = static_cast<int>(layout->o.d.size());
        if (j < 0 || j >= n)
            throw DaeError("verimob::verify_consistent_point: the residual asks for variable " + std::to_string(j) +
                           " of " + std::to_string(n));
        const int dj = layout->o.d[std::size_t(j)];
        if (r < 0 || r > dj)
            throw DaeError("verimob::verify_consistent_point: the residual uses derivative " + std::to_string(r) +
                           " of " + (*names)[std::size_t(j)] + ", above its offset d = " + std::to_string(dj) +
                           ": the offsets do not fit the DAE");
        if (!is_made[std::size_t(j)][std::size_t(r)]) {
            
// <<Set the coefficients of the input series of a component>>
#line 340 "lit/verifieddae.nw"
TaylorGradient x = tape->input();
for (int m = 0; m <= tape->max_order() && r + m <= dj; ++m) {
    const Interval scale = Interval(1.0) / Interval(factorial(m));
    F<Interval> c((*jet)[std::size_t(j)][std::size_t(r + m)] * scale);
    const int u = layout->direction[std::size_t(j)][std::size_t(r + m)];
    if (gradient && u >= 0) {
        c.diff(u, static_cast<int>(layout->determined.size()));
        c.partial(u) = scale;
    }
    x.set(m, c);
}
made[std::size_t(j)][std::size_t(r)] = x;
#line 324 "lit/verifieddae.nw"
            is_made[std::size_t(j)][std::size_t(r)] = 1;
        }
        return made[std::size_t(j)][std::size_t(r)];
    }
};
struct SeriesAccessor {
    SeriesInputs* s;
    TaylorGradient operator()(int j, int r = 0) const { return s->get(j, r); }
};
// <<Evaluate the constraint equations on an interval Taylor tape>>
#line 365 "lit/verifieddae.nw"
struct Values {
    IVector value;       // f_i^(m) over the jet
    IMatrix jacobian;    // its gradient with respect to the determined components (if asked)
};
template <Dae D>
Values evaluate(const D& dae, const Layout& L, double t0, const std::vector<std::vector<Interval>>& jet,
                const std::vector<Equation>& equations, bool gradient) {
    const int n = dae.size(), nz = static_cast<int>(L.determined.size());
    const std::vector<std::string> names = dae.variable_names();
    TaylorTape<F<Interval>> tape(L.max_c);
    TaylorGradient t = tape.input();
    for (int k = 0; k <= L.max_c; ++k) t.set(k, F<Interval>(Interval(k == 0 ? t0 : k == 1 ? 1.0 : 0.0)));
    SeriesInputs in{&tape, &L, &jet, gradient, &names, {}, {}};
    in.made.resize(std::size_t(n));
    in.is_made.resize(std::size_t(n));
    for (int j = 0; j < n; ++j) {
        in.made[std::size_t(j)].resize(std::size_t(L.o.d[std::size_t(j)]) + 1);
        in.is_made[std::size_t(j)].assign(std::size_t(L.o.d[std::size_t(j)]) + 1, 0);
    }
    std::vector<TaylorGradient> f(static_cast<std::size_t>(n));
    
// <<Record the residual and read off the equations>>
#line 390 "lit/verifieddae.nw"
const std::string who = "verimob::verify_consistent_point: DAE '" + dae.name() + "': ";
try {
    dae.residual(t, SeriesAccessor{&in}, f);
} catch (const DaeError&) {
    throw;
} catch (const std::exception& e) {
    throw DaeError(who + "the residual fails in interval Taylor arithmetic at t = " + detail::decimal(t0) + ": " +
                   e.what());
}
if (static_cast<int>(f.size()) != n) throw DaeError(who + "the residual resized f to " + std::to_string(f.size()));
const Eigen::Index ne = Eigen::Index(equations.size());
Values v{IVector::Constant(ne, Interval(0.0)), IMatrix::Constant(ne, nz, Interval(0.0))};
for (std::size_t a = 0; a < equations.size(); ++a) {
    const Equation& e = equations[a];
    try {
        f[std::size_t(e.i)].eval(e.m);
        const F<Interval> c = f[std::size_t(e.i)][e.m];
        const Interval mf(factorial(e.m));
        v.value(Eigen::Index(a)) = c.x() * mf;
        if (gradient)
            for (int u = 0; u < c.size(); ++u) v.jacobian(Eigen::Index(a), u) = c.d(u) * mf;
    } catch (const std::exception& x) {
        throw DaeError(who + equation_name(e) + " cannot be evaluated over the box at t = " + detail::decimal(t0) +
                       ": " + x.what());
    }
}
return v;
#line 386 "lit/verifieddae.nw"
}
// <<Choose the determined components stage by stage>>
#line 427 "lit/verifieddae.nw"
struct LayoutFailure {
    std::string message;
    int equation = -1, derivative = -1;
};
inline bool given(const FixedComponents& fixed, int j, int q, int dj) {
    return q < dj && !fixed.empty() && fixed[std::size_t(j)][std::size_t(q)];
}
template <Dae D>
Layout lay_out(const D& dae, const DaeOffsets& o, double t0, const PointJet<double>& point,
               const FixedComponents& fixed, double threshold) {
    const int n = dae.size();
    const std::vector<std::string> names = dae.variable_names();
    Layout L;
    L.o = o;
    L.max_c = daets_detail::max_offset(o.c);
    L.role.resize(std::size_t(n));
    L.direction.resize(std::size_t(n));
    for (int j = 0; j < n; ++j) {
        const int dj = o.d[std::size_t(j)];
        L.direction[std::size_t(j)].assign(std::size_t(dj) + 1, -1);
        L.role[std::size_t(j)].assign(std::size_t(dj) + 1, ComponentRole::Held);
        for (int q = 0; q < dj; ++q)
            if (given(fixed, j, q, dj)) L.role[std::size_t(j)][std::size_t(q)] = ComponentRole::Given;
    }
    const Eigen::MatrixXd J = system_jacobian(dae, t0, point, o);
    for (int k = -daets_detail::max_offset(o.d); k <= 0; ++k) {
        
// <<Find the rows and the free columns of stage k>>
#line 468 "lit/verifieddae.nw"
std::vector<int> rows, cols;
for (int i = 0; i < n; ++i)
    if (k + o.c[std::size_t(i)] >= 0) rows.push_back(i);
for (int j = 0; j < n; ++j) {
    const int q = k + o.d[std::size_t(j)];
    if (q >= 0 && !given(fixed, j, q, o.d[std::size_t(j)])) cols.push_back(j);
}
if (rows.empty()) continue;
if (cols.empty()) {
    for (int i : rows) L.checked.push_back({i, k + o.c[std::size_t(i)]});
    continue;
}
#line 454 "lit/verifieddae.nw"
        
// <<Pick the determined columns of stage k by a column-pivoted QR>>
#line 483 "lit/verifieddae.nw"
Eigen::MatrixXd A(Eigen::Index(rows.size()), Eigen::Index(cols.size()));
for (std::size_t a = 0; a < rows.size(); ++a)
    for (std::size_t b = 0; b < cols.size(); ++b) A(Eigen::Index(a), Eigen::Index(b)) = J(rows[a], cols[b]);
Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A.rows(), A.cols());
qr.setThreshold(threshold);
qr.compute(A);
if (!A.allFinite() || qr.rank() < A.rows()) {
    std::string free;
    for (int j : cols) free += (free.empty() ? "" : ", ") + component_name(names, {j, k + o.d[std::size_t(j)]});
    const int i0 = rows.front();
    throw LayoutFailure{"stage " + std::to_string(k) + ": its " + std::to_string(rows.size()) +
                        " equations (the first is " + equation_name({i0, k + o.c[std::size_t(i0)]}) + ") have rank " +
                        std::to_string(A.allFinite() ? int(qr.rank()) : 0) + " in the free components {" + free +
                        "} at the floating-point point: the given components over-determine the stage, or the "
                        "system Jacobian is singular", i0, k + o.c[std::size_t(i0)]};
}
for (int i : rows) L.square.push_back({i, k + o.c[std::size_t(i)]});
const auto& pivots = qr.colsPermutation().indices();
for (Eigen::Index b = 0; b < A.rows(); ++b) {
    const int j = cols[std::size_t(pivots(b))];
    L.determined.push_back({j, k + o.d[std::size_t(j)]});
}
#line 455 "lit/verifieddae.nw"
    }
    for (std::size_t u = 0; u < L.determined.size(); ++u) {
        const Component& c = L.determined[u];
        L.direction[std::size_t(c.j)][std::size_t(c.q)] = static_cast<int>(u);
        L.role[std::size_t(c.j)][std::size_t(c.q)] = ComponentRole::Determined;
    }
    require_invariant(L.determined.size() == L.square.size(), "verimob::verify_consistent_point",
                      "the square system has as many determined components as equations");
    return L;
}
// <<Check the input of the verified initialisation>>
#line 812 "lit/verifieddae.nw"
template <Dae D>
void check_input(const D& dae, const DaeOffsets& o, double t0, const std::vector<std::vector<Interval>>& x,
                 const FixedComponents& fixed, bool box) {
    const std::string who = std::string(box ? "verimob::verify_consistent_point_in" : "verimob::verify_consistent_point") +
                            " (DAE '" + dae.name() + "'): ";
    check_dae_size(dae, who.c_str());
    const int n = dae.size();
    const std::vector<std::string> names = dae.variable_names();
    if (static_cast<int>(o.c.size()) != n || static_cast<int>(o.d.size()) != n)
        throw DaeError(who + "the offsets hold " + std::to_string(o.c.size()) + " c and " + std::to_string(o.d.size()) +
                       " d for " + std::to_string(n) + " equations");
    for (int i = 0; i < n; ++i)
        if (o.c[std::size_t(i)] < 0 || o.d[std::size_t(i)] < 0)
            throw DaeError(who + "offset " + std::to_string(i) + " is negative");
    if (!std::isfinite(t0)) throw DaeError(who + "t0 is not finite");
    if (static_cast<int>(x.size()) != n)
        throw DaeError(who + "the jet holds " + std::to_string(x.size()) + " variables for " + std::to_string(n));
    if (!fixed.empty() && static_cast<int>(fixed.size()) != n)
        throw DaeError(who + "the mask of given components has " + std::to_string(fixed.size()) + " rows for " +
                       std::to_string(n) + " variables");
    for (int j = 0; j < n; ++j) {
        const int dj = o.d[std::size_t(j)], count = static_cast<int>(x[std::size_t(j)].size());
        const std::string& name = names[std::size_t(j)];
        if (box ? count != dj + 1 : (count < dj || count > dj + 1))
            throw DaeError(who + "the jet gives " + std::to_string(count) + " values of " + name + "; its offset d = " +
                           std::to_string(dj) + (box ? " needs its derivatives 0.." + std::to_string(dj)
                                                     : " needs its derivatives 0.." + std::to_string(dj - 1) +
                                                           " (and at most the derivative " + std::to_string(dj) + ")"));
        for (const Interval& v : x[std::size_t(j)])
            if (!is_bounded(v)) throw DaeError(who + "an interval of " + name + " is unbounded: " + describe(v));
        if (!fixed.empty() && static_cast<int>(fixed[std::size_t(j)].size()) != dj)
            throw DaeError(who + "the mask of " + name + " has " + std::to_string(fixed[std::size_t(j)].size()) +
                           " entries, its state " + std::to_string(dj));
    }
}
// <<Turn a failure of the layout or of the evaluation into an undecided result>>
#line 787 "lit/verifieddae.nw"
template <class Attempt>
VerifiedConsistentPoint undecided_on_failure(VerifiedConsistentPoint& r, Attempt attempt) {
    try {
        return attempt();
    } catch (const LayoutFailure& f) {
        r.equation = f.equation;
        r.derivative = f.derivative;
        r.message = "undecided: " + f.message;
    } catch (const std::exception& e) {
        r.message = std::string("undecided: ") + e.what();
    }
    r.status = ConsistencyStatus::Undecided;
    return r;
}
#line 67 "lit/verifieddae.nw"
}  // namespace verified_dae_detail
// <<Write the square constraint system as a function for Krawczyk>>
#line 523 "lit/verifieddae.nw"
namespace verified_dae_detail {
template <class U> struct GradientParts { static constexpr bool gradient = false; using value = U; };
template <class S, int N> struct GradientParts<F<S, N>> { static constexpr bool gradient = true; using value = S; };
template <class V> V from_interval_value(const Interval& v) {
    if constexpr (std::is_same_v<V, Interval>) return v;
    else return midpoint_value(v);
}
}  // namespace verified_dae_detail
template <Dae D> class ConsistentSystem {
public:
    ConsistentSystem(const D& dae, verified_dae_detail::Layout layout, double t0,
                     std::vector<std::vector<Interval>> base)
        : dae_(&dae), L_(std::move(layout)), t0_(t0), base_(std::move(base)) {}
    const verified_dae_detail::Layout& layout() const { return L_; }
    int size() const { return static_cast<int>(L_.determined.size()); }
    
// <<Put the determined components into the jet>>
#line 555 "lit/verifieddae.nw"
std::vector<std::vector<Interval>> jet(const IVector& z, bool midpoints) const {
    std::vector<std::vector<Interval>> x = base_;
    if (midpoints)
        for (auto& xj : x)
            for (Interval& v : xj) v = Interval(mid(v));
    for (std::size_t u = 0; u < L_.determined.size(); ++u) {
        const verified_dae_detail::Component& c = L_.determined[u];
        x[std::size_t(c.j)][std::size_t(c.q)] = z(Eigen::Index(u));
    }
    return x;
}
#line 539 "lit/verifieddae.nw"
    template <class U> VectorX<U> operator()(const VectorX<U>& z) const {
        
// <<Evaluate the square system in the solvers' arithmetic>>
#line 569 "lit/verifieddae.nw"
using Parts = verified_dae_detail::GradientParts<U>;
using V = typename Parts::value;
constexpr bool enclosure = std::is_same_v<V, Interval>;
const Eigen::Index nz = z.size();
IVector zi(nz);
int directions = 0;
for (Eigen::Index u = 0; u < nz; ++u) {
    if constexpr (Parts::gradient) { zi(u) = Interval(z(u).x()); directions = std::max(directions, z(u).size()); }
    else zi(u) = Interval(z(u));
}
const verified_dae_detail::Values v =
    verified_dae_detail::evaluate(*dae_, L_, t0_, jet(zi, !enclosure), L_.square, Parts::gradient);
VectorX<U> out(v.value.size());
for (Eigen::Index a = 0; a < v.value.size(); ++a) {
    if constexpr (Parts::gradient) {
        U y(verified_dae_detail::from_interval_value<V>(v.value(a)));
        if (directions > 0) y.diff(0, directions);
        for (int k = 0; k < directions; ++k) {
            V s(0.0);
            for (Eigen::Index u = 0; u < nz; ++u)
                s += verified_dae_detail::from_interval_value<V>(v.jacobian(a, u)) * z(u).d(k);
            y.partial(k) = s;
        }
        out(a) = y;
    } else {
        out(a) = verified_dae_detail::from_interval_value<V>(v.value(a));
    }
}
return out;
#line 541 "lit/verifieddae.nw"
    }
private:
    const D* dae_;
    verified_dae_detail::Layout L_;
    double t0_;
    std::vector<std::vector<Interval>> base_;
};
// <<Assemble the enclosure of the consistent jet>>
#line 608 "lit/verifieddae.nw"
namespace verified_dae_detail {
template <Dae D>
VerifiedConsistentPoint finish(const ConsistentSystem<D>& g, const D& dae, VerifiedConsistentPoint r,
                               const ZeroProof& proof, const std::string& parameters) {
    const verified_dae_detail::Layout& L = g.layout();
    r.proof = proof;
    r.role = L.role;
    if (proof.box.size() == g.size()) r.x = g.jet(proof.box, false);
    if (proof.no_zero()) {
        r.status = ConsistencyStatus::NoConsistentPoint;
        r.message = "no consistent point in the box: " + describe(proof);
        return r;
    }
    if (!proof.unique()) {
        r.status = ConsistencyStatus::Undecided;
        r.message = "Krawczyk's operator proves nothing: " + describe(proof);
        return r;
    }
    
// <<Decide on the checked equations over the enclosure>>
#line 635 "lit/verifieddae.nw"
if (!L.checked.empty()) {
    const IVector c = verified_dae_detail::evaluate(dae, L, r.t, r.x, L.checked, false).value;
    for (std::size_t a = 0; a < L.checked.size(); ++a) {
        const Interval& ca = c(Eigen::Index(a));
        if (ca.lower() == 0.0 && ca.upper() == 0.0) continue;
        r.equation = L.checked[a].i;
        r.derivative = L.checked[a].m;
        const std::string what = verified_dae_detail::equation_name(L.checked[a]) + ", which has no free component, " +
                                 "is " + describe(ca) + " over the enclosure";
        if (!contains(ca, 0.0)) {
            r.status = ConsistencyStatus::NoConsistentPoint;
            r.message = "no consistent point in the box: " + what;
        } else {
            r.status = ConsistencyStatus::Undecided;
            r.message = "undecided: " + what + ", not exactly zero (the given components over-determine it)";
        }
        return r;
    }
}
#line 627 "lit/verifieddae.nw"
    r.status = ConsistencyStatus::Proved;
    r.message = "unique consistent point proved in the box" + parameters + " (" + proof.detail + ")";
    return r;
}
}  // namespace verified_dae_detail
// <<Verify a consistent point near a guess>>
#line 671 "lit/verifieddae.nw"
template <Dae D>
VerifiedConsistentPoint verify_consistent_point(const D& dae, const DaeOffsets& o, double t0,
                                                const std::vector<std::vector<Interval>>& x0,
                                                const FixedComponents& fixed = {},
                                                const ConsistencyOptions& options = {}) {
    verified_dae_detail::check_input(dae, o, t0, x0, fixed, false);
    VerifiedConsistentPoint r;
    r.t = t0;
    r.x = x0;
    
// <<Find the floating-point consistent point at the midpoints>>
#line 697 "lit/verifieddae.nw"
std::vector<std::vector<double>> guess(x0.size());
for (std::size_t j = 0; j < x0.size(); ++j)
    for (const Interval& v : x0[j]) guess[j].push_back(mid(v));
const DaetsIntegrator<D> solver(dae, o, options.daets);
const ConsistentPoint c = solver.consistent_point(t0, PointJet<double>(guess), fixed);
if (!c.ok()) {
    r.equation = c.equation;
    r.message = "undecided: no floating-point consistent point near the guess, so there is nothing to verify: " +
                c.message;
    return r;
}
r.floating = c.x;
#line 681 "lit/verifieddae.nw"
    return verified_dae_detail::undecided_on_failure(r, [&] {
        const verified_dae_detail::Layout L = verified_dae_detail::lay_out(dae, o, t0, r.floating, fixed,
                                                                           options.pivot_threshold);
        
// <<Set the given components to their intervals and hold the others>>
#line 712 "lit/verifieddae.nw"
std::vector<std::vector<Interval>> base(x0.size());
bool given_intervals = false;
for (std::size_t j = 0; j < x0.size(); ++j)
    for (std::size_t q = 0; q < L.role[j].size(); ++q) {
        const bool g_q = L.role[j][q] == ComponentRole::Given;
        base[j].push_back(g_q ? x0[j][q] : Interval(r.floating(int(j), int(q))));
        given_intervals = given_intervals || (g_q && width(x0[j][q]) > 0.0);
    }
#line 685 "lit/verifieddae.nw"
        const ConsistentSystem<D> g(dae, L, t0, base);
        Eigen::VectorXd z0(g.size());
        for (int u = 0; u < g.size(); ++u) z0(u) = mid(base[std::size_t(L.determined[std::size_t(u)].j)]
                                                            [std::size_t(L.determined[std::size_t(u)].q)]);
        r.x = base;
        const ZeroProof proof = verify_near(g, z0, options.nonlinear);
        return verified_dae_detail::finish(g, dae, r, proof, given_intervals ? " for every value of the given components" : "");
    });
}
// <<Verify a consistent point in a box>>
#line 733 "lit/verifieddae.nw"
template <Dae D>
VerifiedConsistentPoint verify_consistent_point_in(const D& dae, const DaeOffsets& o, double t0,
                                                   const std::vector<std::vector<Interval>>& box,
                                                   const FixedComponents& fixed = {},
                                                   const ConsistencyOptions& options = {}) {
    verified_dae_detail::check_input(dae, o, t0, box, fixed, true);
    VerifiedConsistentPoint r;
    r.t = t0;
    r.x = box;
    std::vector<std::vector<double>> midpoint(box.size());
    for (std::size_t j = 0; j < box.size(); ++j)
        for (const Interval& v : box[j]) midpoint[j].push_back(mid(v));
    r.floating = PointJet<double>(midpoint);
    return verified_dae_detail::undecided_on_failure(r, [&] {
        const verified_dae_detail::Layout L = verified_dae_detail::lay_out(dae, o, t0, r.floating, fixed,
                                                                           options.pivot_threshold);
        r.role = L.role;
        
// <<Exclude the box when an equation has no zero in it>>
#line 762 "lit/verifieddae.nw"
std::vector<verified_dae_detail::Equation> all = L.square;
all.insert(all.end(), L.checked.begin(), L.checked.end());
const IVector range = verified_dae_detail::evaluate(dae, L, t0, box, all, false).value;
for (std::size_t a = 0; a < all.size(); ++a)
    if (!contains(range(Eigen::Index(a)), 0.0)) {
        r.status = ConsistencyStatus::NoConsistentPoint;
        r.equation = all[a].i;
        r.derivative = all[a].m;
        r.message = "no consistent point in the box: " + verified_dae_detail::equation_name(all[a]) +
                    " ranges over " + describe(range(Eigen::Index(a))) + " on it, without 0";
        return r;
    }
#line 751 "lit/verifieddae.nw"
        const ConsistentSystem<D> g(dae, L, t0, box);
        IVector Z(g.size());
        for (int u = 0; u < g.size(); ++u)
            Z(u) = box[std::size_t(L.determined[std::size_t(u)].j)][std::size_t(L.determined[std::size_t(u)].q)];
        const ZeroProof proof = krawczyk(g, Z, options.nonlinear);
        return verified_dae_detail::finish(g, dae, r, proof, " for every value of the given and held components");
    });
}
// <<Declare the status of a verified DAE integration>>
#line 1238 "lit/verifieddae.nw"
enum class VerifiedDaeStatus { Completed, InconsistentInitialSet, StructuralFailure, SingularSystemJacobian,
                               OdeBreakdown };
inline const char* to_string(VerifiedDaeStatus s) {
    switch (s) {
        case VerifiedDaeStatus::Completed: return "completed";
        case VerifiedDaeStatus::InconsistentInitialSet: return "inconsistent initial set";
        case VerifiedDaeStatus::StructuralFailure: return "structural failure";
        case VerifiedDaeStatus::SingularSystemJacobian: return "singular system Jacobian inside the enclosure";
        case VerifiedDaeStatus::OdeBreakdown: return "the verified ODE solver broke down";
    }
    return "?";
}
// <<Declare the options and the result of the verified DAE integrator>>
#line 1274 "lit/verifieddae.nw"
struct MechanicalInitialSet {
    IVector q, v;                                // given: the set; the others: guesses
    std::vector<bool> q_given, v_given;
};
struct MechanicalInitialCurve {                  // integrate_with_taylor_models from a curve
    VectorX<TaylorModel> q, v;                   // given: the set as models in s; the others: guesses
    std::vector<bool> q_given, v_given;
};
inline LohnerOptions underlying_ode_defaults() {
    LohnerOptions o;
    o.basis = BasisKind::QR;                     // the identity basis wraps exponentially here
    o.tolerance = 1e-13;
    return o;
}
inline TaylorModelIvpOptions underlying_ode_taylor_model_defaults() {
    TaylorModelIvpOptions o;
    o.order = 10;                                // the interval solve inside makes each order costly
    o.tolerance = 1e-12;
    return o;
}
struct VerifiedDaeOptions {
    LohnerOptions ode = underlying_ode_defaults();   // the solver of the underlying ODE
    TaylorModelIvpOptions taylor_models = underlying_ode_taylor_model_defaults();   // integrate_with_taylor_models
    std::vector<double> outputs;                 // contracted onto the manifold there
    int max_pieces = 1, initial_pieces = 1;      // splitting of the initial set
    ConsistencyOptions consistency{};            // initialisation and contraction
    ConstraintStabilisation stabilisation = ConstraintStabilisation::critical(1.5);   // of the underlying ODE
};
struct VerifiedDaeOutput {
    double t = 0.0;
    IVector ode;                                 // the ODE solver's enclosure of (q, v)
    IVector state;                               // contracted with g = 0, g' = 0
    IVector lambda;                              // the multipliers
    bool unique = false;                         // Krawczyk also proved uniqueness, in every piece
};
// <<Declare the result of the verified DAE integration>>
#line 1313 "lit/verifieddae.nw"
struct VerifiedDaeResult {
    std::vector<std::string> names, multiplier_names;    // q, q', and lambda
    VerifiedDaeStatus status = VerifiedDaeStatus::Completed;
    std::string message;
    double t0 = 0.0, t_reached = 0.0, cpu_seconds = 0.0;
    VerifiedConsistentPoint initial;             // the consistent initial set
    SplitResult ode;                             // the underlying ODE, piece by piece
    std::vector<VerifiedDaeOutput> outputs;
    bool completed() const { return status == VerifiedDaeStatus::Completed; }
    const VerifiedDaeOutput& at(double t) const {
        for (const VerifiedDaeOutput& o : outputs)
            if (o.t == t) return o;
        throw std::out_of_range("verimob::VerifiedDaeResult::at: t = " + detail::decimal(t) + " is no output reached");
    }
    void write_csv(const std::string& path) const;
};
// <<Write the outputs of a verified DAE integration as CSV>>
#line 1337 "lit/verifieddae.nw"
inline void VerifiedDaeResult::write_csv(const std::string& path) const {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("verimob::VerifiedDaeResult::write_csv: cannot open " + path);
    out << 't';
    for (const auto& n : names) out << ',' << n << "_lo," << n << "_hi";
    for (const auto& n : multiplier_names) out << ',' << n << "_lo," << n << "_hi";
    for (const auto& n : names) out << ',' << n << "_ode_lo," << n << "_ode_hi";
    out << '\n';
    const auto bounds = [&](const IVector& x) {
        for (Eigen::Index i = 0; i < x.size(); ++i)
            out << ',' << detail::format_bound(x(i).lower(), 17, false) << ','
                << detail::format_bound(x(i).upper(), 17, true);
    };
    for (const VerifiedDaeOutput& o : outputs) {
        out << detail::format_bound(o.t, 17, false);
        bounds(o.state);
        bounds(o.lambda);
        bounds(o.ode);
        out << '\n';
    }
}
// <<Define the verified DAE integrator>>
#line 1422 "lit/verifieddae.nw"
template <MechanicalDae M> class VerifiedDaeIntegrator {
public:
    explicit VerifiedDaeIntegrator(M m, VerifiedDaeOptions options = {})
        : ode_(m, options.stabilisation), dae_(std::move(m)), o_(std::move(options)) {}
    const VerifiedDaeOptions& options() const { return o_; }
    const UnderlyingOde<M>& underlying_ode() const { return ode_; }
    
// <<Integrate by Lohner's method or by Taylor models>>
#line 1382 "lit/verifieddae.nw"
VerifiedDaeResult integrate(const MechanicalInitialSet& x0, double t0, double t_end) const {
    LohnerOptions lo = o_.ode;
    lo.stop_at.insert(lo.stop_at.end(), o_.outputs.begin(), o_.outputs.end());
    const LohnerIntegrator<UnderlyingOde<M>> solver(ode_, lo);
    return run(x0, t0, t_end, [&](const IVector& x, double a, double b, const std::vector<std::string>& names) {
        return solver.integrate(x, a, b, names);
    });
}
VerifiedDaeResult integrate_with_taylor_models(const MechanicalInitialSet& x0, double t0, double t_end) const {
    return run(x0, t0, t_end, [&](const IVector& x, double a, double b, const std::vector<std::string>& names) {
        return TaylorModelIntegrator<UnderlyingOde<M>>(ode_, o_.taylor_models).integrate(x, a, b, names);
    });
}
// <<Integrate by Lohner's method or by Taylor models>>
#line 1404 "lit/verifieddae.nw"
VerifiedDaeResult integrate_with_taylor_models(const MechanicalInitialCurve& x0, double t0, double t_end) const {
    return run(box_of_curve(x0), t0, t_end,
               [&](const IVector& proved, double a, double b, const std::vector<std::string>& names) {
                   CurveStart start;
                   try {
                       start = consistent_curve(x0, proved, a);
                   } catch (const InvariantError&) {
                       throw;
                   } catch (const std::exception& e) {
                       start.failure = std::string("the Taylor models of the initial curve fail: ") + e.what();
                   }
                   if (!start.failure.empty()) return failed_piece(a, start.failure);
                   return TaylorModelIntegrator<UnderlyingOde<M>>(ode_, o_.taylor_models).integrate(start.x, a, b, names);
               });
}
#line 1429 "lit/verifieddae.nw"
private:
    template <class Solve>
    VerifiedDaeResult run(const MechanicalInitialSet& x0, double t0, double t_end, const Solve& solve) const {
        const std::clock_t cpu_start = std::clock();
        VerifiedDaeResult r;
        
// <<Check the initial set and the output times>>
#line 1469 "lit/verifieddae.nw"
const int nq = dae_.mechanical().positions();
const auto refuse = [&](const std::string& what) {
    throw std::invalid_argument("verimob::VerifiedDaeIntegrator (DAE '" + dae_.name() + "'): " + what);
};
if (x0.q.size() != nq || x0.v.size() != nq || int(x0.q_given.size()) != nq || int(x0.v_given.size()) != nq)
    refuse("the initial set needs " + std::to_string(nq) + " positions, velocities and mask entries each");
if (!std::isfinite(t0) || !std::isfinite(t_end) || !(t_end > t0))
    refuse("the interval [" + detail::decimal(t0) + ", " + detail::decimal(t_end) + "] is empty or not finite");
for (std::size_t k = 0; k < o_.outputs.size(); ++k)
    if (!(o_.outputs[k] > t0 && o_.outputs[k] <= t_end) || (k > 0 && !(o_.outputs[k] > o_.outputs[k - 1])))
        refuse("output time " + detail::decimal(o_.outputs[k]) + " is not in (t0, t_end] in increasing order");
#line 1435 "lit/verifieddae.nw"
        r.names = ode_.names();
        const std::vector<std::string> all = dae_.variable_names();
        r.multiplier_names.assign(all.begin() + nq, all.end());
        r.t0 = r.t_reached = t0;
        const auto stop = [&](VerifiedDaeStatus s, const std::string& why) {
            r.status = s;
            r.message = why;
            r.cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
            return r;
        };
        
// <<Check that the DAE has the offsets of the mechanical form>>
#line 1488 "lit/verifieddae.nw"
DaeOffsets offsets;
try {
    const DaeStructure s = analyse_structure(dae_, t0);
    if (s.status != StructureStatus::Ok)
        return stop(VerifiedDaeStatus::StructuralFailure, std::string("the structural analysis reports ") +
                                                              to_string(s.status) + ": " + s.message);
    offsets = s.offsets;
} catch (const std::exception& e) {
    return stop(VerifiedDaeStatus::StructuralFailure, std::string("the structural analysis fails: ") + e.what());
}
const int nc = dae_.mechanical().constraints();
for (int i = 0; i < nq + nc; ++i)
    if (offsets.c[std::size_t(i)] != (i < nq ? 0 : 2) || offsets.d[std::size_t(i)] != (i < nq ? 2 : 0))
        return stop(VerifiedDaeStatus::StructuralFailure,
                    "offsets c_" + std::to_string(i) + " = " + std::to_string(offsets.c[std::size_t(i)]) + ", d_" +
                        std::to_string(i) + " = " + std::to_string(offsets.d[std::size_t(i)]) +
                        " are not those of the mechanical form (c = 0 and d = 2 for the positions, c = 2 and d = 0 "
                        "for the constraints and multipliers)");
#line 1446 "lit/verifieddae.nw"
        
// <<Prove the consistent initial set>>
#line 1539 "lit/verifieddae.nw"
const FixedComponents fixed = mask(x0, nc);
IVector start(2 * nq);
for (int j = 0; j < nq; ++j) {
    start(j) = x0.q_given[std::size_t(j)] ? x0.q(j) : Interval(mid(x0.q(j)));
    start(nq + j) = x0.v_given[std::size_t(j)] ? x0.v(j) : Interval(mid(x0.v(j)));
}
r.initial = verify_consistent_point(dae_, offsets, t0, guess(start), fixed, o_.consistency);
if (!r.initial.proved()) {
    std::vector<std::vector<double>> point(std::size_t(nq + nc));
    for (int j = 0; j < nq; ++j) point[std::size_t(j)] = {mid(start(j)), mid(start(nq + j)), 0.0};
    for (int k = 0; k < nc; ++k) point[std::size_t(nq + k)] = {0.0};
    const Eigen::MatrixXd J = system_jacobian(dae_, t0, PointJet<double>(point), offsets);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
    if (!J.allFinite() || qr.rank() < J.rows())
        return stop(VerifiedDaeStatus::SingularSystemJacobian,
                    "the system Jacobian [M G^T; G 0] is singular at the initial guess, t = " + detail::decimal(t0) +
                        " (rank " + std::to_string(J.allFinite() ? int(qr.rank()) : 0) + " of " +
                        std::to_string(J.rows()) + ")");
    return stop(VerifiedDaeStatus::InconsistentInitialSet,
                "no consistent initial set proved at t = " + detail::decimal(t0) + ": " + r.initial.message);
}
#line 1447 "lit/verifieddae.nw"
        
// <<Integrate the underlying ODE from the pieces of the initial set>>
#line 1569 "lit/verifieddae.nw"
const auto run_piece = [&](const IVector& piece) {
    const VerifiedConsistentPoint p = verify_consistent_point(dae_, offsets, t0, guess(piece), fixed, o_.consistency);
    if (!p.proved()) return failed_piece(t0, p.message);
    return solve(state_of(p, nq), t0, t_end, r.names);
};
r.ode = split_and_integrate(run_piece, start, t_end, o_.max_pieces, o_.initial_pieces);
r.t_reached = r.ode.t_reached;
#line 1448 "lit/verifieddae.nw"
        
// <<Contract the enclosures at the output times>>
#line 1600 "lit/verifieddae.nw"
std::string failure;
VerifiedDaeStatus status = VerifiedDaeStatus::Completed;
if (!r.ode.pieces.empty() && r.ode.status != IvpStatus::Completed) {
    const bool init = r.ode.message.rfind(piece_failed, 0) == 0;
    status = init ? VerifiedDaeStatus::InconsistentInitialSet
         : r.ode.status == IvpStatus::EvaluationError ? VerifiedDaeStatus::SingularSystemJacobian
                                                      : VerifiedDaeStatus::OdeBreakdown;
    failure = std::string(to_string(status)) + " at t = " + detail::decimal(r.ode.t_reached) + " (" +
              to_string(r.ode.status) + "): " + r.ode.message;
}
for (const double t : o_.outputs) {
    if (t > r.t_reached || (t == r.t_reached && status != VerifiedDaeStatus::Completed)) break;
    try {
        r.outputs.push_back(contract_outputs(r.ode, offsets, t));
    } catch (const LinearSystemError& e) {
        status = VerifiedDaeStatus::SingularSystemJacobian;
        failure = std::string(to_string(status)) + " at t = " + detail::decimal(t) + ": " + e.what();
        r.t_reached = t;
        break;
    }
}
if (status != VerifiedDaeStatus::Completed) return stop(status, failure);
r.message = "completed: verified to t = " + detail::decimal(t_end) + " from " + std::to_string(r.ode.pieces.size()) +
            " piece(s), " + std::to_string(r.outputs.size()) + " outputs contracted onto the manifold";
#line 1449 "lit/verifieddae.nw"
        r.cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
        return r;
    }
    
// <<Make the jet guess and the mask of the given components>>
#line 1513 "lit/verifieddae.nw"
std::vector<std::vector<Interval>> guess(const IVector& x) const {
    const int nq = dae_.mechanical().positions(), nc = dae_.mechanical().constraints();
    std::vector<std::vector<Interval>> jet(std::size_t(nq + nc));
    for (int j = 0; j < nq; ++j) jet[std::size_t(j)] = {x(j), x(nq + j)};
    return jet;
}
static FixedComponents mask(const MechanicalInitialSet& x0, int nc) {
    FixedComponents fixed(std::size_t(x0.q.size()) + std::size_t(nc));
    for (Eigen::Index j = 0; j < x0.q.size(); ++j)
        fixed[std::size_t(j)] = {bool(x0.q_given[std::size_t(j)]), bool(x0.v_given[std::size_t(j)])};
    return fixed;
}
static IVector state_of(const VerifiedConsistentPoint& p, int nq) {
    IVector x(2 * nq);
    for (int j = 0; j < nq; ++j) { x(j) = p(j, 0); x(nq + j) = p(j, 1); }
    return x;
}
#line 1453 "lit/verifieddae.nw"
    
// <<Report a piece whose consistent initialisation fails>>
#line 1582 "lit/verifieddae.nw"
static constexpr const char* piece_failed = "the consistent initialisation of a piece fails: ";
static IvpResult failed_piece(double t0, const std::string& why) {
    IvpResult failed;
    failed.t0 = failed.t_reached = t0;
    failed.status = IvpStatus::EvaluationError;
    failed.message = piece_failed + why;
    return failed;
}
#line 1454 "lit/verifieddae.nw"
    
// <<Check the initial curve and make its box>>
#line 1793 "lit/verifieddae.nw"
MechanicalInitialSet box_of_curve(const MechanicalInitialCurve& c) const {
    const int nq = dae_.mechanical().positions(), nc = dae_.mechanical().constraints();
    const auto refuse = [&](const std::string& what) {
        throw std::invalid_argument("verimob::VerifiedDaeIntegrator (DAE '" + dae_.name() + "'): " + what);
    };
    if (c.q.size() != nq || c.v.size() != nq || int(c.q_given.size()) != nq || int(c.v_given.size()) != nq)
        refuse("the initial curve needs " + std::to_string(nq) + " positions, velocities and mask entries each");
    if (o_.max_pieces != 1 || o_.initial_pieces != 1)
        refuse("an initial curve is integrated as one piece: max_pieces and initial_pieces must be 1");
    const auto determined = [&](const std::vector<bool>& given) { return int(std::count(given.begin(), given.end(), false)); };
    if (determined(c.q_given) != nc || determined(c.v_given) != nc)
        refuse("an initial curve needs one determined position and one determined velocity per constraint (" +
               std::to_string(nc) + " each), not " + std::to_string(determined(c.q_given)) + " and " +
               std::to_string(determined(c.v_given)));
    
// <<Make the box of the initial curve from its models>>
#line 1817 "lit/verifieddae.nw"
MechanicalInitialSet box{IVector(nq), IVector(nq), c.q_given, c.v_given};
for (int j = 0; j < 2 * nq; ++j) {
    const TaylorModel& m = j < nq ? c.q(j) : c.v(j - nq);
    if (m.order() != o_.taylor_models.order || m.vars() != c.q(0).vars() || m.vars() < 1)
        refuse("model " + ode_.names()[std::size_t(j)] + " of the initial curve has order " + std::to_string(m.order()) +
               " in " + std::to_string(m.vars()) + " variables; the Taylor-model solver needs order " +
               std::to_string(o_.taylor_models.order) + " and the same variables in every model");
    (j < nq ? box.q(j) : box.v(j - nq)) = m.range();
}
return box;
#line 1808 "lit/verifieddae.nw"
}
#line 1455 "lit/verifieddae.nw"
    
// <<Prove Taylor models of the consistent states along the initial curve>>
#line 1830 "lit/verifieddae.nw"
struct CurveStart { VectorX<TaylorModel> x; std::string failure; };
CurveStart consistent_curve(const MechanicalInitialCurve& c, const IVector& proved, double t0) const {
    const detail::IeeeScope ieee;
    const int nq = dae_.mechanical().positions();
    const int order = c.q(0).order(), vars = c.q(0).vars();
    VectorX<TaylorModel> x(2 * nq);
    std::vector<Eigen::Index> D;                         // the determined components of the state
    for (int j = 0; j < 2 * nq; ++j) {
        x(j) = j < nq ? c.q(j) : c.v(j - nq);
        if (!(j < nq ? c.q_given[std::size_t(j)] : c.v_given[std::size_t(j - nq)])) D.push_back(j);
    }
    const Eigen::Index m = Eigen::Index(D.size());
    const TaylorModel time = TaylorModel::constant(order, vars, Interval(t0));
    const auto residual = [&](const auto& z) {           // (g, g') with z in the determined components
        using U = typename std::decay_t<decltype(z)>::Scalar;
        VectorX<U> state(2 * nq);
        for (int j = 0; j < 2 * nq; ++j) state(j) = U(x(j));
        for (Eigen::Index k = 0; k < m; ++k) state(D[std::size_t(k)]) = z(k);
        return ode_.invariants(state, U(time));
    };
    VectorX<TaylorModel> z(m);
    for (Eigen::Index k = 0; k < m; ++k)
        z(k) = TaylorModel::polynomial(order, vars, x(D[std::size_t(k)]).coefficients());
    
// <<Approximate the determined components by Newton's method in Taylor models>>
#line 1859 "lit/verifieddae.nw"
Eigen::MatrixXd C(m, m);
{
    const MatrixX<TaylorModel> J = value_and_jacobian(residual, z).second;
    for (Eigen::Index i = 0; i < m; ++i)
        for (Eigen::Index j = 0; j < m; ++j) C(i, j) = J(i, j).constant_term();
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(C);
    if (!C.allFinite() || !qr.isInvertible())
        return {{}, "the Jacobian of the invariants in the determined components is singular on the initial curve"};
    C = qr.inverse();
}
const auto apply_C = [&](const VectorX<TaylorModel>& H, Eigen::Index i) {          // (C H)_i
    TaylorModel acc = TaylorModel::constant(order, vars, Interval(0.0));
    for (Eigen::Index j = 0; j < m; ++j) acc += H(j).scaled(C(i, j));
    return acc;
};
for (int iteration = 0; iteration < 12; ++iteration) {
    const VectorX<TaylorModel> H = residual(z);
    for (Eigen::Index i = 0; i < m; ++i)
        z(i) = TaylorModel::polynomial(order, vars, (z(i) - apply_C(H, i)).coefficients());
}
#line 1854 "lit/verifieddae.nw"
    
// <<Enclose the determined components along the curve by Krawczyk's operator>>
#line 1882 "lit/verifieddae.nw"
IVector E(m);
for (Eigen::Index i = 0; i < m; ++i) {
    const Interval box = proved(D[std::size_t(i)]), along = bound_ldb(z(i), 4);
    if (!subset(along, box))
        return {{}, "the approximation of the consistent " + ode_.names()[std::size_t(D[std::size_t(i)])] + ", " +
                        describe(along) + ", leaves the box proved for it, " + describe(box)};
    E(i) = box - along;                                  // holds z*(p) - z(s) for every s
}
VectorX<TaylorModel> CH(m);
const VectorX<TaylorModel> H = residual(z);
for (Eigen::Index i = 0; i < m; ++i) CH(i) = apply_C(H, i);
for (int sweep = 0; sweep < 20; ++sweep) {
    VectorX<TaylorModel> Z(m);
    for (Eigen::Index i = 0; i < m; ++i) Z(i) = TaylorModel::polynomial(order, vars, z(i).coefficients(), E(i));
    IVector B(m);
    
// <<Bound Krawczyk's operator in Taylor models over the tube>>
#line 1912 "lit/verifieddae.nw"
const MatrixX<TaylorModel> J = value_and_jacobian(residual, Z).second;
for (Eigen::Index i = 0; i < m; ++i) {
    TaylorModel k = -CH(i);                              // K_i - z_i
    for (Eigen::Index j = 0; j < m; ++j) {
        TaylorModel e = TaylorModel::constant(order, vars, Interval(i == j ? 1.0 : 0.0));   // (I - C J)_ij
        for (Eigen::Index l = 0; l < m; ++l) e -= J(l, j).scaled(C(i, l));
        k += e.scaled(E(j));
    }
    B(i) = k.range();
}
#line 1898 "lit/verifieddae.nw"
    
// <<Intersect the tube with Krawczyk's image>>
#line 1929 "lit/verifieddae.nw"
bool shrunk = false;
for (Eigen::Index i = 0; i < m; ++i) {
    const std::optional<Interval> both = intersect(E(i), B(i));
    require_invariant(both.has_value(), "verimob::VerifiedDaeIntegrator::consistent_curve",
                      "Krawczyk's image in Taylor models meets the tube it was computed over");
    shrunk = shrunk || width(*both) < 0.5 * width(E(i));
    E(i) = *both;
}
#line 1899 "lit/verifieddae.nw"
    if (!shrunk) break;
}
VectorX<TaylorModel> start = x;
for (Eigen::Index k = 0; k < m; ++k)
    start(D[std::size_t(k)]) = TaylorModel::polynomial(order, vars, z(k).coefficients(), E(k));
return {start, ""};
#line 1855 "lit/verifieddae.nw"
}
#line 1456 "lit/verifieddae.nw"
    
// <<Contract one enclosure onto the manifold>>
#line 1639 "lit/verifieddae.nw"
VerifiedDaeOutput contract(const IVector& X, const DaeOffsets& o, double t) const {
    const int nq = dae_.mechanical().positions(), nc = dae_.mechanical().constraints();
    IVector dx, L;
    try {
        dx = ode_(X, Interval(t));
        L = ode_.multipliers(X, Interval(t));
    } catch (const LinearSystemError&) {
        throw;
    } catch (const std::exception& e) {
        throw LinearSystemError(std::string("the augmented system over the enclosure fails: ") + e.what());
    }
    
// <<Choose the dependent positions by a column-pivoted QR of G>>
#line 1662 "lit/verifieddae.nw"
Eigen::VectorXd qm(nq);
for (int j = 0; j < nq; ++j) qm(j) = mid(X(j));
Eigen::MatrixXd G;
dae_.mechanical().constraint_jacobian(t, qm, G);
Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(G);
std::vector<bool> dependent(std::size_t(nq), false);
for (int k = 0; k < nc && k < nq; ++k) dependent[std::size_t(qr.colsPermutation().indices()(k))] = true;
FixedComponents fixed(std::size_t(nq + nc));
for (int j = 0; j < nq; ++j) fixed[std::size_t(j)] = {!dependent[std::size_t(j)], !dependent[std::size_t(j)]};
#line 1651 "lit/verifieddae.nw"
    std::vector<std::vector<Interval>> box(std::size_t(nq + nc));
    for (int j = 0; j < nq; ++j) box[std::size_t(j)] = {X(j), X(nq + j), dx(nq + j)};
    for (int k = 0; k < nc; ++k) box[std::size_t(nq + k)] = {L(k)};
    const VerifiedConsistentPoint p = verify_consistent_point_in(dae_, o, t, box, fixed, o_.consistency);
    require_invariant(p.status != ConsistencyStatus::NoConsistentPoint, "verimob::VerifiedDaeIntegrator",
                      "the enclosure of the ODE solver holds a consistent state (a DAE solution)");
    
// <<Intersect the enclosure with Krawczyk's image>>
#line 1678 "lit/verifieddae.nw"
VerifiedDaeOutput out{t, X, X, L, p.proved()};
for (int j = 0; j < nq; ++j)
    for (int r = 0; r < 2; ++r) {
        const std::optional<Interval> c = intersect(X(r * nq + j), p(j, r));
        require_invariant(c.has_value(), "verimob::VerifiedDaeIntegrator",
                          "the contracted enclosure meets the ODE solver's enclosure");
        out.state(r * nq + j) = *c;
    }
for (int k = 0; k < nc; ++k) {
    const std::optional<Interval> c = intersect(L(k), p(nq + k, 0));
    require_invariant(c.has_value(), "verimob::VerifiedDaeIntegrator", "the multipliers' enclosures meet");
    out.lambda(k) = *c;
}
return out;
#line 1658 "lit/verifieddae.nw"
}
#line 1457 "lit/verifieddae.nw"
    
// <<Contract the enclosures of every piece at an output>>
#line 1695 "lit/verifieddae.nw"
VerifiedDaeOutput contract_outputs(const SplitResult& s, const DaeOffsets& o, double t) const {
    std::optional<VerifiedDaeOutput> h;
    for (const IvpResult& piece : s.pieces) {
        VerifiedDaeOutput c = contract(piece.at(t), o, t);
        if (!h) { h = std::move(c); continue; }
        h->ode = hull(h->ode, c.ode);
        h->state = hull(h->state, c.state);
        h->lambda = hull(h->lambda, c.lambda);
        h->unique = h->unique && c.unique;
    }
    require_invariant(h.has_value(), "verimob::VerifiedDaeIntegrator", "at least one piece");
    return *h;
}
#line 1458 "lit/verifieddae.nw"
    UnderlyingOde<M> ode_;
    MechanicalDaeResidual<M> dae_;
    VerifiedDaeOptions o_;
};
template <MechanicalDae M> using TMoVerifiedDAEIntegrator = VerifiedDaeIntegrator<M>;
#line 76 "lit/verifieddae.nw"
}  // namespace verimob
