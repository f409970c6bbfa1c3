// Tangled from lit/dae.nw by notangle; do not edit: edit lit/dae.nw and run make tangle.
#line 694 "lit/dae.nw"
// verimob/mechanical_system_dae.hpp — the equations of motion of a closed loop as a DAE:
// MechanicalSystemDAE (TMoMechanicalSystemDAE) and the family of DAE models (lit/dae.nw).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "verimob/closed_loop.hpp"
#include "verimob/dae.hpp"

namespace verimob {
// <<Define the element that applies the chord multipliers>>
#line 713 "lit/dae.nw"
template <class T> class ChordMultiplierElement final : public Element<T> {
public:
    explicit ChordMultiplierElement(ChordList<T> chords) : chords_(std::move(chords)) {
        for (std::size_t c = 0; c < chords_.size(); ++c) {
            frames_.push_back(chords_[c].from());
            frames_.push_back(chords_[c].to());
            for (int r = 0; r < chords_[c].size(); ++r)
                multipliers_.push_back(LinearVariable<T>("lambda" + std::to_string(multipliers_.size() + 1)));
        }
    }
    std::string kind() const override { return "chord multipliers"; }
    std::vector<Frame<T>> inputs() const override { return frames_; }
    std::vector<JointVariable<T>> variables_solved() const override {
        return std::vector<JointVariable<T>>(multipliers_.begin(), multipliers_.end());
    }
    const std::vector<LinearVariable<T>>& multipliers() const { return multipliers_; }
    void force(Workspace<T>& ws, const Slots& s, const Pass<T>& pass) const override;
private:
    ChordList<T> chords_;
    std::vector<Frame<T>> frames_;
    std::vector<LinearVariable<T>> multipliers_;
};
// <<Define the element that applies the chord multipliers>>
#line 738 "lit/dae.nw"
template <class T>
void ChordMultiplierElement<T>::force(Workspace<T>& ws, const Slots& s, const Pass<T>& pass) const {
    if (!pass.applied_forces) return;
    std::vector<T> mu(multipliers_.size());
    for (std::size_t k = 0; k < mu.size(); ++k) mu[k] = -ws.coordinate(s.coordinates[k]).q;   // mu = -lambda
    std::size_t row = 0;
    for (std::size_t c = 0; c < chords_.size(); ++c) {
        FrameState<T>& A = ws.frame(s.frames[2 * c]);
        FrameState<T>& B = ws.frame(s.frames[2 * c + 1]);
        BaseWrench<T> on_a, on_b;
        chords_[c].wrenches(BaseMotion<T>(A), BaseMotion<T>(B), mu.data() + row, on_a, on_b);
        A.f = add3(A.f, mul_transposed(A.R, on_a.f)); A.tau = add3(A.tau, mul_transposed(A.R, on_a.tau));
        B.f = add3(B.f, mul_transposed(B.R, on_b.f)); B.tau = add3(B.tau, mul_transposed(B.R, on_b.tau));
        row += static_cast<std::size_t>(chords_[c].size());
    }
}
// <<Define the mechanical system in DAE form>>
#line 767 "lit/dae.nw"
template <class T> class MechanicalSystemDAE {
public:
    MechanicalSystemDAE(VariableList<T> q, MapChain<T> chain, ChordList<T> chords, Frame<T> base, Axis up,
                        T g = param_cast<T>(Interval("9.81")))
        : chords_(checked(std::move(chords), q.size())),
          load_(std::make_shared<ChordMultiplierElement<T>>(chords_)),
          system_(build(std::move(q), std::move(chain), std::move(base), up, std::move(g))) {}
    int positions() const { return system_.dof(); }
    int constraints() const { return chords_.conditions(); }
    std::string name() const { return "mechanical system DAE"; }
    std::vector<std::string> position_names() const {
        std::vector<std::string> names;
        for (const auto& v : system_.variables()) names.push_back(v.name());
        return names;
    }
    const MechanicalSystem<T>& system() const { return system_; }
    const ChordList<T>& chords() const { return chords_; }
// <<Evaluate the pieces of the mechanical form through the chain>>
#line 827 "lit/dae.nw"
void mass_matrix(const VectorX<T>& q, MatrixX<T>& M) const { M = system_.mass_matrix(q); }
void forces(const T& t, const VectorX<T>& q, const VectorX<T>& v, VectorX<T>& f) const {
    f = system_.generalized_forces(q, v, t);
}
void constraint(const T& t, const VectorX<T>& q, VectorX<T>& g) const {
    const VectorX<T> zero = VectorX<T>::Constant(q.size(), T(0.0));
    gaps(system_.kinematics(q, zero, zero), g);
}
void constraint_jacobian(const T& t, const VectorX<T>& q, MatrixX<T>& G) const {
    const int nq = positions(), nc = constraints();
    G.resize(nc, nq);
    const VectorX<T> zero = VectorX<T>::Constant(nq, T(0.0));
    for (int j = 0; j < nq; ++j) {
        VectorX<T> unit = zero;
        unit(j) = T(1.0);
        const Workspace<T> ws = system_.kinematics(q, unit, zero);
        int row = 0;
        for (std::size_t c = 0; c < chords_.size(); ++c) {
            std::vector<T> gd(static_cast<std::size_t>(chords_[c].size())), gdd(gd.size());
            chords_[c].rates(BaseMotion<T>(ws[chords_[c].from()]), BaseMotion<T>(ws[chords_[c].to()]), gd.data(),
                             gdd.data());
            for (std::size_t r = 0; r < gd.size(); ++r) G(row++, j) = gd[r];
        }
    }
}
void gaps(const Workspace<T>& ws, VectorX<T>& g) const {
    g.resize(constraints());
    int row = 0;
    for (std::size_t c = 0; c < chords_.size(); ++c) {
        std::vector<T> gc(static_cast<std::size_t>(chords_[c].size()));
        chords_[c].gap(BaseMotion<T>(ws[chords_[c].from()]), BaseMotion<T>(ws[chords_[c].to()]), gc.data());
        for (const T& v : gc) g(row++) = v;
    }
}
// <<Evaluate the DAE residual in one dynamic pass>>
#line 869 "lit/dae.nw"
template <class X> void residual(const T& t, const X& x, std::vector<T>& f) const {
    const int nq = positions(), nc = constraints();
    VectorX<T> q(nq), qd(nq), qdd(nq), g;
    for (int j = 0; j < nq; ++j) { q(j) = x(j, 0); qd(j) = x(j, 1); qdd(j) = x(j, 2); }
    Workspace<T> ws = system_.workspace();
    for (int k = 0; k < nc; ++k) ws.at(load_->multipliers()[static_cast<std::size_t>(k)]).q = x(nq + k, 0);
    const VectorX<T> r = system_.inverse_dynamics(ws, q, qd, qdd, t);
    gaps(ws, g);
    for (int i = 0; i < nq; ++i) f[static_cast<std::size_t>(i)] = r(i);
    for (int k = 0; k < nc; ++k) f[static_cast<std::size_t>(nq + k)] = g(k);
}
#line 786 "lit/dae.nw"
private:
// <<Check the chords and extend the chain by the multipliers>>
#line 795 "lit/dae.nw"
static ChordList<T> checked(ChordList<T> chords, std::size_t coordinates) {
    const std::string who = "verimob::MechanicalSystemDAE";
    if (chords.size() == 0)
        throw MechanicsError(who + ": the chord list is empty; a chain without loop closures is a MechanicalSystem");
    for (std::size_t c = 0; c < chords.size(); ++c)
        if (const std::string why = chords[c].incomplete(); !why.empty())
            throw MechanicsError(who + ": chord " + std::to_string(c + 1) + " (" + chords[c].kind() + "): " + why);
    if (static_cast<std::size_t>(chords.conditions()) >= coordinates)
        throw MechanicsError(who + ": the chord list imposes " + std::to_string(chords.conditions()) +
                             " conditions on " + std::to_string(coordinates) +
                             " coordinates and over-constrains the chain (no motion is left)");
    return chords;
}
MechanicalSystem<T> build(VariableList<T> q, MapChain<T> chain, Frame<T> base, Axis up, T g) const {
    struct Handle { std::shared_ptr<Element<T>> e; std::shared_ptr<Element<T>> element() const { return e; } };
    chain << Handle{load_};
    try {
        return MechanicalSystem<T>(std::move(q), std::move(chain), std::move(base), up, std::move(g));
    } catch (const MechanicsError& e) {
        throw MechanicsError(std::string("verimob::MechanicalSystemDAE (chain extended by the chord multipliers): ") +
                             e.what());
    }
}
#line 788 "lit/dae.nw"
    ChordList<T> chords_;
    std::shared_ptr<ChordMultiplierElement<T>> load_;
    MechanicalSystem<T> system_;
};
// <<Define a family of DAE models over every arithmetic>>
#line 894 "lit/dae.nw"
template <template <class> class Model, class Params> class DaeFamily {
public:
    explicit DaeFamily(Params p = Params{}) : params_(std::move(p)), cache_(std::make_shared<ModelCache>()) {}
    const Params& params() const { return params_; }
    template <class U> const Model<U>& model() const { return cache_->template get<Model<U>>(params_); }
    int positions() const { return model<double>().system.positions(); }
    int constraints() const { return model<double>().system.constraints(); }
    int size() const { return positions() + constraints(); }
    std::string name() const { return model<double>().name(); }
    std::vector<std::string> position_names() const { return model<double>().system.position_names(); }
    std::vector<std::string> variable_names() const {
        std::vector<std::string> names = position_names();
        for (int k = 0; k < constraints(); ++k) names.push_back("lambda" + std::to_string(k + 1));
        return names;
    }
    template <class S, class X> void residual(const S& t, const X& x, std::vector<S>& f) const {
        model<S>().system.residual(t, x, f);
    }
    template <class S> void mass_matrix(const VectorX<S>& q, MatrixX<S>& M) const { model<S>().system.mass_matrix(q, M); }
    template <class S> void forces(const S& t, const VectorX<S>& q, const VectorX<S>& v, VectorX<S>& f) const {
        model<S>().system.forces(t, q, v, f);
    }
    template <class S> void constraint(const S& t, const VectorX<S>& q, VectorX<S>& g) const {
        model<S>().system.constraint(t, q, g);
    }
    template <class S> void constraint_jacobian(const S& t, const VectorX<S>& q, MatrixX<S>& G) const {
        model<S>().system.constraint_jacobian(t, q, G);
    }
private:
    Params params_;
    std::shared_ptr<ModelCache> cache_;
};
// <<Give the DAE formulation MOBILE's names>>
#line 929 "lit/dae.nw"
template <class T> using TMoMechanicalSystemDAE = MechanicalSystemDAE<T>;
using MoMechanicalSystemDAE = MechanicalSystemDAE<double>;
#line 709 "lit/dae.nw"
}  // namespace verimob
