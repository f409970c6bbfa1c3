// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 1469 "lit/mechanics.nw"
// verimob/mechanics.hpp — kinetostatic transmission elements and the equations of motion.
#pragma once
#include <concepts>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeindex>
#include <unordered_map>
#include <utility>
#include <vector>
#include <Eigen/LU>
#include "verimob/ad.hpp"
#include "verimob/linalg.hpp"

namespace verimob {
#line 264 "lit/mechanics.nw"
class MechanicsError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

template <class T> std::string describe_value(const T& x) {
    if constexpr (requires(std::ostream& os) { os << x; }) {
        std::ostringstream s; s << x; return s.str();
    } else {
        return "(a value of a type without output)";
    }
}
#line 290 "lit/mechanics.nw"
template <class T> struct ParamCast;     // customisation point: static T from(const Interval&)
template <> struct ParamCast<double> {
    static double from(const Interval& x) { return mid(x); }
};
template <> struct ParamCast<Interval> {
    static Interval from(const Interval& x) { return x; }
};
template <class W>
    requires requires { typename W::value_type; } &&
             std::constructible_from<W, typename W::value_type> &&
             requires(const Interval& x) { ParamCast<typename W::value_type>::from(x); }
struct ParamCast<W> {
    static W from(const Interval& x) { return W(ParamCast<typename W::value_type>::from(x)); }
};
template <class T> T param_cast(const Interval& x) { return ParamCast<T>::from(x); }
#line 312 "lit/mechanics.nw"
enum class Axis { x, y, z };
inline const char* axis_name(Axis a) { return a == Axis::x ? "x" : a == Axis::y ? "y" : "z"; }
inline int axis_index(Axis a) { return static_cast<int>(a); }
#line 336 "lit/mechanics.nw"
template <class T> bool known_zero(const T& x) {
    if constexpr (std::is_same_v<T, double>) return x == 0.0;
    else if constexpr (std::is_same_v<T, Interval>) return x.lower() == 0.0 && x.upper() == 0.0;
    else if constexpr (requires { { x.is_constant() } -> std::convertible_to<bool>; x[0]; })
        return x.is_constant() && known_zero(x[0]);                  // a Taylor constant
    else if constexpr (requires { { x.size() } -> std::convertible_to<int>; x.x(); })
        return x.size() == 0 && known_zero(x.x());                    // a gradient constant
    else return false;
}
template <class T> T sparse_mul(const T& a, const T& b) {
    if (known_zero(a) || known_zero(b)) return T(0.0);
    return a * b;
}
template <class T> T sparse_add(const T& a, const T& b) {
    if (known_zero(a)) return b;
    if (known_zero(b)) return a;
    return a + b;
}
template <class T> T sparse_sub(const T& a, const T& b) {
    if (known_zero(b)) return a;
    if (known_zero(a)) return -b;
    return a - b;
}
#line 364 "lit/mechanics.nw"
template <class T> Vector3<T> zero3() { return Vector3<T>(T(0.0), T(0.0), T(0.0)); }
template <class T> Matrix3<T> identity3() {
    Matrix3<T> R;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = T(i == j ? 1.0 : 0.0);
    return R;
}
template <class T> Vector3<T> add3(const Vector3<T>& a, const Vector3<T>& b) {
    return Vector3<T>(sparse_add(a(0), b(0)), sparse_add(a(1), b(1)), sparse_add(a(2), b(2)));
}
template <class T> Vector3<T> sub3(const Vector3<T>& a, const Vector3<T>& b) {
    return Vector3<T>(sparse_sub(a(0), b(0)), sparse_sub(a(1), b(1)), sparse_sub(a(2), b(2)));
}
template <class T> Vector3<T> scale3(const Vector3<T>& a, const T& s) {
    return Vector3<T>(sparse_mul(a(0), s), sparse_mul(a(1), s), sparse_mul(a(2), s));
}
template <class T> T dot(const Vector3<T>& a, const Vector3<T>& b) {
    return sparse_add(sparse_add(sparse_mul(a(0), b(0)), sparse_mul(a(1), b(1))), sparse_mul(a(2), b(2)));
}
template <class T> Vector3<T> cross(const Vector3<T>& a, const Vector3<T>& b) {
    return Vector3<T>(sparse_sub(sparse_mul(a(1), b(2)), sparse_mul(a(2), b(1))),
                      sparse_sub(sparse_mul(a(2), b(0)), sparse_mul(a(0), b(2))),
                      sparse_sub(sparse_mul(a(0), b(1)), sparse_mul(a(1), b(0))));
}
template <class T> Vector3<T> mul(const Matrix3<T>& A, const Vector3<T>& v) {
    return Vector3<T>(dot(Vector3<T>(A.row(0).transpose()), v), dot(Vector3<T>(A.row(1).transpose()), v),
                      dot(Vector3<T>(A.row(2).transpose()), v));
}
template <class T> Vector3<T> mul_transposed(const Matrix3<T>& A, const Vector3<T>& v) {
    return Vector3<T>(dot(Vector3<T>(A.col(0)), v), dot(Vector3<T>(A.col(1)), v), dot(Vector3<T>(A.col(2)), v));
}
template <class T> Matrix3<T> mul(const Matrix3<T>& A, const Matrix3<T>& B) {
    Matrix3<T> C;
    for (int j = 0; j < 3; ++j) C.col(j) = mul(A, Vector3<T>(B.col(j)));
    return C;
}
template <class T> Vector3<T> unit3(Axis a) {
    Vector3<T> e = zero3<T>(); e(axis_index(a)) = T(1.0); return e;
}
#line 419 "lit/mechanics.nw"
template <class T> struct FrameState {
    std::string name;
    Matrix3<T> R = identity3<T>();                                    // frame -> K0 coordinates
    Vector3<T> r = zero3<T>();                                        // origin, in K0
    Vector3<T> omega = zero3<T>(), v = zero3<T>();                   // in frame coordinates
    Vector3<T> alpha = zero3<T>(), a = zero3<T>();                   // in frame coordinates
    Vector3<T> f = zero3<T>(), tau = zero3<T>();                     // wrench about the origin
};

template <class T> class Frame {
public:
    Frame() : s_(std::make_shared<FrameState<T>>()) {}
    explicit Frame(std::string name) : Frame() { s_->name = std::move(name); }
    Frame& named(std::string name) { s_->name = std::move(name); return *this; }
    FrameState<T>& state() const { return *s_; }
    const std::string& name() const { return s_->name; }
    const Matrix3<T>& R() const { return s_->R; }
    const Vector3<T>& r() const { return s_->r; }
    const Vector3<T>& omega() const { return s_->omega; }
    const Vector3<T>& v() const { return s_->v; }
    const Vector3<T>& alpha() const { return s_->alpha; }
    const Vector3<T>& a() const { return s_->a; }
    const Vector3<T>& f() const { return s_->f; }
    const Vector3<T>& tau() const { return s_->tau; }
    const void* id() const { return s_.get(); }
    std::string describe() const { return s_->name.empty() ? std::string("an unnamed frame") : "frame '" + s_->name + "'"; }
private:
    std::shared_ptr<FrameState<T>> s_;
};
#line 459 "lit/mechanics.nw"
enum class VariableKind { angular, linear };

template <class T> struct VariableState {
    std::string name;
    VariableKind kind;
    T q = T(0.0), qd = T(0.0), qdd = T(0.0);
    T applied = T(0.0), phi = T(0.0);
};

template <class T> class JointVariable {
public:
    VariableState<T>& state() const { return *s_; }
    T& q() const { return s_->q; }
    T& qd() const { return s_->qd; }
    T& qdd() const { return s_->qdd; }
    VariableKind kind() const { return s_->kind; }
    const std::string& name() const { return s_->name; }
    JointVariable& named(std::string name) { s_->name = std::move(name); return *this; }
    const void* id() const { return s_.get(); }
    std::string describe() const {
        return s_->name.empty() ? std::string("an unnamed variable") : "variable '" + s_->name + "'";
    }
protected:
    explicit JointVariable(VariableKind k) : s_(std::make_shared<VariableState<T>>()) { s_->kind = k; }
private:
    std::shared_ptr<VariableState<T>> s_;
};
template <class T> struct AngularVariable : JointVariable<T> {
    AngularVariable() : JointVariable<T>(VariableKind::angular) {}
    explicit AngularVariable(std::string name) : AngularVariable() { this->named(std::move(name)); }
};
template <class T> struct LinearVariable : JointVariable<T> {
    LinearVariable() : JointVariable<T>(VariableKind::linear) {}
    explicit LinearVariable(std::string name) : LinearVariable() { this->named(std::move(name)); }
};
#line 505 "lit/mechanics.nw"
template <class T> struct Pass {
    bool applied_forces;    // gravity and force laws act (false: unit-acceleration pass)
    const T* time;
};

template <class T> class Element {
public:
    virtual ~Element() = default;
    virtual std::string kind() const = 0;                       // "revolute joint about x", ...
    virtual std::vector<Frame<T>> inputs() const = 0;           // frames it reads
    virtual std::vector<Frame<T>> outputs() const { return {}; }   // frames it drives
    virtual std::vector<JointVariable<T>> variables_read() const { return {}; }
    virtual std::vector<JointVariable<T>> variables_driven() const { return {}; }
    virtual void position() {}                                  // R, r of the outputs from q
    virtual void motion() {}                                    // velocities, accelerations
    virtual void force(const Pass<T>&) {}                       // wrenches back to the inputs
    std::string label;                                          // the user's name, may be empty
};

template <class T>
std::string describe_element(const Element<T>& e, std::size_t index) {
    std::string s = "element " + std::to_string(index + 1) + " of the map chain (" + e.kind();
    if (!e.label.empty()) s += " '" + e.label + "'";
    return s + ")";
}

// An element handle: a user-facing value type sharing one Element.
template <class H, class T>
concept ElementHandle = requires(const H& h) {
    { h.element() } -> std::convertible_to<std::shared_ptr<Element<T>>>;
};
#line 546 "lit/mechanics.nw"
template <class T> class JointElement final : public Element<T> {
public:
    JointElement(Frame<T> in, Frame<T> out, JointVariable<T> var, std::optional<Axis> named,
                 Vector3<T> u)
        : in_(std::move(in)), out_(std::move(out)), var_(std::move(var)), named_(named), u_(std::move(u)) {
        
#line 580 "lit/mechanics.nw"
const T e = dot(u_, u_) - 1.0;
if (!certainly_positive(T(1e-12) - e) || !certainly_positive(T(1e-12) + e))
    throw MechanicsError("verimob::ElementaryJoint (" + kind() + "): the axis must be a unit vector; |u|^2 = " +
                         describe_value(T(dot(u_, u_))));
#line 552 "lit/mechanics.nw"
    }
    std::string kind() const override {
        return std::string(revolute() ? "revolute" : "prismatic") + " joint about " +
               (named_ ? axis_name(*named_) : "a given axis");
    }
    std::vector<Frame<T>> inputs() const override { return {in_}; }
    std::vector<Frame<T>> outputs() const override { return {out_}; }
    std::vector<JointVariable<T>> variables_driven() const override { return {var_}; }
    void position() override;
    void motion() override;
    void force(const Pass<T>&) override;
private:
    bool revolute() const { return var_.kind() == VariableKind::angular; }
    
#line 614 "lit/mechanics.nw"
Vector3<T> rotate(const Vector3<T>& v, bool transposed) const {
    if (!named_) return transposed ? mul_transposed(rot_, v) : mul(rot_, v);
    const int i = (axis_index(*named_) + 1) % 3, j = (axis_index(*named_) + 2) % 3;
    const T s = transposed ? T(-s_) : s_;
    Vector3<T> r = v;
    r(i) = sparse_sub(sparse_mul(c_, v(i)), sparse_mul(s, v(j)));
    r(j) = sparse_add(sparse_mul(s, v(i)), sparse_mul(c_, v(j)));
    return r;
}
Vector3<T> along(const Vector3<T>& v, const T& amount) const {     // v + u * amount
    if (!named_) return add3(v, scale3(u_, amount));
    Vector3<T> r = v;
    r(axis_index(*named_)) = sparse_add(r(axis_index(*named_)), amount);
    return r;
}
T component(const Vector3<T>& v) const {                          // u . v
    return named_ ? v(axis_index(*named_)) : dot(u_, v);
}
#line 566 "lit/mechanics.nw"
    Frame<T> in_, out_;
    JointVariable<T> var_;
    std::optional<Axis> named_;
    Vector3<T> u_;
    T c_ = T(1.0), s_ = T(0.0);   // cos q, sin q (set by position())
    Matrix3<T> rot_;              // Rot(u, q) about a general axis (set by position())
};
#line 590 "lit/mechanics.nw"
template <class T> class ElementaryJoint {
public:
    ElementaryJoint(Frame<T> in, Frame<T> out, JointVariable<T> var, Axis axis)
        : e_(std::make_shared<JointElement<T>>(std::move(in), std::move(out), std::move(var), axis,
                                               unit3<T>(axis))) {}
    ElementaryJoint(Frame<T> in, Frame<T> out, JointVariable<T> var, Vector3<T> axis)
        : e_(std::make_shared<JointElement<T>>(std::move(in), std::move(out), std::move(var),
                                               std::nullopt, std::move(axis))) {}
    ElementaryJoint& named(std::string name) { e_->label = std::move(name); return *this; }
    std::shared_ptr<Element<T>> element() const { return e_; }
private:
    std::shared_ptr<JointElement<T>> e_;
};
#line 639 "lit/mechanics.nw"
template <class T> void JointElement<T>::position() {
    const FrameState<T>& in = in_.state();
    FrameState<T>& out = out_.state();
    if (!revolute()) {
        out.R = in.R;
        out.r = add3(in.r, mul(in.R, scale3(u_, var_.q())));
        return;
    }
    c_ = cos(var_.q());
    s_ = sin(var_.q());
    if (!named_) {
        const T one_c = 1.0 - c_;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) rot_(a, b) = one_c * u_(a) * u_(b) + (a == b ? c_ : T(0.0));
        rot_(1, 2) -= s_ * u_(0); rot_(2, 1) += s_ * u_(0);
        rot_(2, 0) -= s_ * u_(1); rot_(0, 2) += s_ * u_(1);
        rot_(0, 1) -= s_ * u_(2); rot_(1, 0) += s_ * u_(2);
        out.R = mul(in.R, rot_);
    } else {
        out.R = in.R;
        for (int k = 0; k < 3; ++k) out.R.row(k) = rotate(Vector3<T>(in.R.row(k).transpose()), true).transpose();
    }
    out.r = in.r;
}
#line 671 "lit/mechanics.nw"
template <class T> void JointElement<T>::motion() {
    const FrameState<T>& in = in_.state();
    FrameState<T>& out = out_.state();
    const T& qd = var_.qd();
    const T& qdd = var_.qdd();
    const Vector3<T> Uqd = along(zero3<T>(), qd);
    if (revolute()) {
        out.omega = rotate(along(in.omega, qd), true);
        out.alpha = rotate(along(add3(in.alpha, cross(in.omega, Uqd)), qdd), true);
        out.v = rotate(in.v, true);
        out.a = rotate(in.a, true);
    } else {
        const Vector3<T> d = along(zero3<T>(), var_.q());
        const Vector3<T> w_d = cross(in.omega, d);
        out.omega = in.omega;
        out.alpha = in.alpha;
        out.v = along(add3(in.v, w_d), qd);
        out.a = along(add3(add3(in.a, cross(in.alpha, d)),
                           add3(cross(in.omega, w_d), scale3(cross(in.omega, Uqd), T(2.0)))), qdd);
    }
}
#line 701 "lit/mechanics.nw"
template <class T> void JointElement<T>::force(const Pass<T>&) {
    FrameState<T>& in = in_.state();
    const FrameState<T>& out = out_.state();
    VariableState<T>& v = var_.state();
    if (revolute()) {
        in.f = add3(in.f, rotate(out.f, false));
        in.tau = add3(in.tau, rotate(out.tau, false));
        v.phi = sparse_add(component(out.tau), v.applied);
    } else {
        const Vector3<T> d = along(zero3<T>(), var_.q());
        in.f = add3(in.f, out.f);
        in.tau = add3(in.tau, add3(out.tau, cross(d, out.f)));
        v.phi = sparse_add(component(out.f), v.applied);
    }
}
#line 724 "lit/mechanics.nw"
template <class T> class LinkElement final : public Element<T> {
public:
    LinkElement(Frame<T> in, Frame<T> out, Vector3<T> l, std::optional<Matrix3<T>> rot)
        : in_(std::move(in)), out_(std::move(out)), l_(std::move(l)), rot_(std::move(rot)) {
        if (rot_)                                     // columns orthonormal to 1e-12
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    const T e = dot(Vector3<T>(rot_->col(i)), Vector3<T>(rot_->col(j))) - (i == j ? 1.0 : 0.0);
                    if (!certainly_positive(T(1e-12) - e) || !certainly_positive(T(1e-12) + e))
                        throw MechanicsError("verimob::RigidLink: the rotation is not orthonormal (column " +
                                             std::to_string(i + 1) + " . column " + std::to_string(j + 1) +
                                             " deviates by " + describe_value(e) + ")");
                }
    }
    std::string kind() const override { return rot_ ? "rigid link with rotation" : "rigid link"; }
    std::vector<Frame<T>> inputs() const override { return {in_}; }
    std::vector<Frame<T>> outputs() const override { return {out_}; }
    void position() override {
        const FrameState<T>& in = in_.state();
        FrameState<T>& out = out_.state();
        out.r = add3(in.r, mul(in.R, l_));
        out.R = rot_ ? mul(in.R, *rot_) : in.R;
    }
    
#line 772 "lit/mechanics.nw"
void motion() override {
    const FrameState<T>& in = in_.state();
    FrameState<T>& out = out_.state();
    const Vector3<T> w_l = cross(in.omega, l_);
    const Vector3<T> v = add3(in.v, w_l), a = add3(in.a, add3(cross(in.alpha, l_), cross(in.omega, w_l)));
    if (rot_) {
        out.omega = mul_transposed(*rot_, in.omega); out.alpha = mul_transposed(*rot_, in.alpha);
        out.v = mul_transposed(*rot_, v);            out.a = mul_transposed(*rot_, a);
    } else {
        out.omega = in.omega; out.alpha = in.alpha; out.v = v; out.a = a;
    }
}
void force(const Pass<T>&) override {
    FrameState<T>& in = in_.state();
    const FrameState<T>& out = out_.state();
    const Vector3<T> f = rot_ ? mul(*rot_, out.f) : out.f;
    in.f = add3(in.f, f);
    in.tau = add3(in.tau, add3(rot_ ? mul(*rot_, out.tau) : out.tau, cross(l_, f)));
}
#line 748 "lit/mechanics.nw"
private:
    Frame<T> in_, out_;
    Vector3<T> l_;         // offset in input coordinates
    std::optional<Matrix3<T>> rot_;
};

template <class T> class RigidLink {
public:
    RigidLink(Frame<T> in, Frame<T> out, Vector3<T> l)
        : e_(std::make_shared<LinkElement<T>>(std::move(in), std::move(out), std::move(l), std::nullopt)) {}
    RigidLink(Frame<T> in, Frame<T> out, Vector3<T> l, Matrix3<T> rotation)
        : e_(std::make_shared<LinkElement<T>>(std::move(in), std::move(out), std::move(l), std::move(rotation))) {}
    RigidLink& named(std::string name) { e_->label = std::move(name); return *this; }
    std::shared_ptr<Element<T>> element() const { return e_; }
private:
    std::shared_ptr<LinkElement<T>> e_;
};
#line 802 "lit/mechanics.nw"
template <class T> class MassBody final : public Element<T> {
public:
    MassBody(Frame<T> K, T m, Vector3<T> c, std::optional<Matrix3<T>> I)
        : K_(std::move(K)), m_(std::move(m)), c_(std::move(c)), I_(std::move(I)) {
        
#line 825 "lit/mechanics.nw"
const std::string who = "verimob::MassElement (" + kind() + " at " + K_.describe() + ")";
if (!certainly_positive(m_))
    throw MechanicsError(who + ": the mass must be certainly positive, got m = " + describe_value(m_));
if (I_) {
    const Matrix3<T>& J = *I_;
    const T scale = J(0, 0) + J(1, 1) + J(2, 2) + 1.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < i; ++j)
            if (!certainly_positive(T(1e-12) * scale - (J(i, j) - J(j, i))) ||
                !certainly_positive(T(1e-12) * scale + (J(i, j) - J(j, i))))
                throw MechanicsError(who + ": the inertia tensor is not symmetric");
    const T m1 = J(0, 0), m2 = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
    const T m3 = J(0, 0) * (J(1, 1) * J(2, 2) - J(1, 2) * J(2, 1)) -
                 J(0, 1) * (J(1, 0) * J(2, 2) - J(1, 2) * J(2, 0)) +
                 J(0, 2) * (J(1, 0) * J(2, 1) - J(1, 1) * J(2, 0));
    for (const T* minor : {&m1, &m2, &m3})
        if (certainly_positive(-*minor))
            throw MechanicsError(who + ": the inertia tensor is not positive semidefinite (a leading minor is " +
                                 describe_value(*minor) + ")");
}
#line 807 "lit/mechanics.nw"
    }
    std::string kind() const override { return I_ ? "rigid body" : "point mass"; }
    std::vector<Frame<T>> inputs() const override { return {K_}; }
    void force(const Pass<T>&) override;
private:
    Frame<T> K_;
    T m_;
    Vector3<T> c_;
    std::optional<Matrix3<T>> I_;
};
#line 865 "lit/mechanics.nw"
template <class T> class MassElement {
public:
    MassElement(Frame<T> K, T m) : MassElement(std::move(K), std::move(m), zero3<T>()) {}
    MassElement(Frame<T> K, T m, Vector3<T> c)
        : e_(std::make_shared<MassBody<T>>(std::move(K), std::move(m), std::move(c), std::nullopt)) {}
    MassElement(Frame<T> K, T m, Vector3<T> c, Matrix3<T> inertia)
        : e_(std::make_shared<MassBody<T>>(std::move(K), std::move(m), std::move(c), std::move(inertia))) {}
    MassElement& named(std::string name) { e_->label = std::move(name); return *this; }
    std::shared_ptr<Element<T>> element() const { return e_; }
private:
    std::shared_ptr<MassBody<T>> e_;
};
#line 854 "lit/mechanics.nw"
template <class T> void MassBody<T>::force(const Pass<T>&) {
    FrameState<T>& K = K_.state();
    const Vector3<T> w_c = cross(K.omega, c_);
    const Vector3<T> F = scale3(add3(K.a, add3(cross(K.alpha, c_), cross(K.omega, w_c))), T(-m_));
    K.f = add3(K.f, F);
    K.tau = add3(K.tau, cross(c_, F));
    if (I_) K.tau = sub3(K.tau, add3(mul(*I_, K.alpha), cross(K.omega, mul(*I_, K.omega))));
}
#line 891 "lit/mechanics.nw"
template <class T> class SpringDamperElement final : public Element<T> {
public:
    SpringDamperElement(Frame<T> A, Frame<T> B, T k, T l0, T d)
        : A_(std::move(A)), B_(std::move(B)), k_(std::move(k)), l0_(std::move(l0)), d_(std::move(d)) {}
    std::string kind() const override { return "spring-damper"; }
    std::vector<Frame<T>> inputs() const override { return {A_, B_}; }
    void force(const Pass<T>& pass) override {
        if (!pass.applied_forces) return;
        FrameState<T>& A = A_.state();
        FrameState<T>& B = B_.state();
        const Vector3<T> dr = sub3(B.r, A.r);
        const T l = sqrt(dot(dr, dr));
        if (!certainly_positive(l))
            throw MechanicsError("verimob::SpringDamper '" + this->label + "': length not certainly positive: " +
                                 describe_value(l));
        const Vector3<T> e = dr / l;
        const Vector3<T> dv = sub3(mul(B.R, B.v), mul(A.R, A.v));
        const Vector3<T> pull = scale3(e, T(k_ * (l - l0_) + d_ * dot(e, dv)));    // on A, in K0
        A.f = add3(A.f, mul_transposed(A.R, pull));
        B.f = sub3(B.f, mul_transposed(B.R, pull));
    }
private:
    Frame<T> A_, B_;
    T k_, l0_, d_;
};

template <class T> class SpringDamper {
public:
    SpringDamper(Frame<T> A, Frame<T> B, T stiffness, T rest_length, T damping)
        : e_(std::make_shared<SpringDamperElement<T>>(std::move(A), std::move(B), std::move(stiffness),
                                                      std::move(rest_length), std::move(damping))) {}
    SpringDamper& named(std::string name) { e_->label = std::move(name); return *this; }
    std::shared_ptr<Element<T>> element() const { return e_; }
private:
    std::shared_ptr<SpringDamperElement<T>> e_;
};
#line 937 "lit/mechanics.nw"
template <class T> class JointForceElement final : public Element<T> {
public:
    using Law = std::function<T(const T& q, const T& qd, const T& t)>;
    JointForceElement(JointVariable<T> var, Law law) : var_(std::move(var)), law_(std::move(law)) {}
    std::string kind() const override { return "joint force"; }
    std::vector<Frame<T>> inputs() const override { return {}; }
    std::vector<JointVariable<T>> variables_read() const override { return {var_}; }
    void force(const Pass<T>& pass) override {
        if (!pass.applied_forces) return;
        VariableState<T>& v = var_.state();
        v.applied += law_(v.q, v.qd, *pass.time);
    }
private:
    JointVariable<T> var_;
    Law law_;
};

template <class T> class JointForce {
public:
    JointForce(JointVariable<T> var, typename JointForceElement<T>::Law law)
        : e_(std::make_shared<JointForceElement<T>>(std::move(var), std::move(law))) {}
    JointForce& named(std::string name) { e_->label = std::move(name); return *this; }
    std::shared_ptr<Element<T>> element() const { return e_; }
private:
    std::shared_ptr<JointForceElement<T>> e_;
};
#line 971 "lit/mechanics.nw"
template <class T> class MapChain {
public:
    template <ElementHandle<T> H> MapChain& operator<<(const H& h) {
        elements_.push_back(h.element());
        return *this;
    }
    MapChain& operator<<(const MapChain& sub) {
        const auto copy = sub.elements_;                 // chain << chain appends a copy of itself
        elements_.insert(elements_.end(), copy.begin(), copy.end());
        return *this;
    }
    const std::vector<std::shared_ptr<Element<T>>>& elements() const { return elements_; }
private:
    std::vector<std::shared_ptr<Element<T>>> elements_;
};

template <class T> class VariableList {
public:
    VariableList& operator<<(const JointVariable<T>& v) { vars_.push_back(v); return *this; }
    std::size_t size() const { return vars_.size(); }
    const JointVariable<T>& operator[](std::size_t i) const { return vars_[i]; }
    auto begin() const { return vars_.begin(); }
    auto end() const { return vars_.end(); }
private:
    std::vector<JointVariable<T>> vars_;
};
#line 1228 "lit/mechanics.nw"
template <class T>
VectorX<T> solve_spd(const MatrixX<T>& M, const VectorX<T>& b, const std::string& who) {
    const Eigen::Index n = M.rows();
    MatrixX<T> L(n, n);
    VectorX<T> D(n), x(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        T d = M(j, j);
        for (Eigen::Index k = 0; k < j; ++k) d -= L(j, k) * L(j, k) * D(k);
        if (!certainly_positive(d))
            throw MechanicsError(who + ": the mass matrix is not certainly positive definite: pivot D" +
                                 std::to_string(j + 1) + " = " + describe_value(d));
        D(j) = d;
        for (Eigen::Index i = j + 1; i < n; ++i) {
            T s = M(i, j);
            for (Eigen::Index k = 0; k < j; ++k) s -= L(i, k) * L(j, k) * D(k);
            L(i, j) = s / d;
        }
    }
    
#line 1252 "lit/mechanics.nw"
for (Eigen::Index i = 0; i < n; ++i) {
    T y = b(i);
    for (Eigen::Index k = 0; k < i; ++k) y -= L(i, k) * x(k);
    x(i) = y;
}
for (Eigen::Index i = 0; i < n; ++i) x(i) = x(i) / D(i);
for (Eigen::Index i = n - 1; i >= 0; --i)
    for (Eigen::Index k = i + 1; k < n; ++k) x(i) -= L(k, i) * x(k);
#line 1247 "lit/mechanics.nw"
    return x;
}
#line 1291 "lit/mechanics.nw"
template <class T> double midpoint_value(const T& x) {
    if constexpr (std::is_same_v<T, double>) return x;
    else if constexpr (std::is_same_v<T, Interval>) return mid(x);
    else if constexpr (requires { x.x(); }) return midpoint_value(x.x());     // F<S>
    else return midpoint_value(x[0]);                                         // T<S>
}
#line 1300 "lit/mechanics.nw"
template <class T>
VectorX<T> solve_preconditioned(const MatrixX<T>& M, const VectorX<T>& b, const std::string& who) {
    const Eigen::Index n = M.rows();
    Eigen::MatrixXd Mm(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) Mm(i, j) = midpoint_value(M(i, j));
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(Mm);
    if (!lu.isInvertible())
        throw MechanicsError(who + ": the midpoint of the mass matrix is singular");
    const Eigen::MatrixXd R = lu.inverse();
    MatrixX<T> A(n, n);
    VectorX<T> c(n);
    
#line 1319 "lit/mechanics.nw"
for (Eigen::Index i = 0; i < n; ++i) {
    c(i) = T(0.0);
    for (Eigen::Index k = 0; k < n; ++k) c(i) += R(i, k) * b(k);
    for (Eigen::Index j = 0; j < n; ++j) {
        A(i, j) = T(0.0);
        for (Eigen::Index k = 0; k < n; ++k) A(i, j) += R(i, k) * M(k, j);
    }
}
#line 1313 "lit/mechanics.nw"
    
#line 1330 "lit/mechanics.nw"
for (Eigen::Index j = 0; j < n; ++j) {
    if (!certainly_positive(A(j, j)))          // RM is close to I: its pivots are near 1
        throw MechanicsError(who + ": the preconditioned mass matrix has pivot " + std::to_string(j + 1) +
                             " = " + describe_value(A(j, j)) + ", not certainly positive");
    for (Eigen::Index i = j + 1; i < n; ++i) {
        const T l = A(i, j) / A(j, j);
        for (Eigen::Index k = j + 1; k < n; ++k) A(i, k) -= l * A(j, k);
        c(i) -= l * c(j);
    }
}
for (Eigen::Index i = n - 1; i >= 0; --i) {
    for (Eigen::Index k = i + 1; k < n; ++k) c(i) -= A(i, k) * c(k);
    c(i) = c(i) / A(i, i);
}
#line 1314 "lit/mechanics.nw"
    return c;
}
#line 1347 "lit/mechanics.nw"
template <class T> constexpr bool is_interval_based() {
    if constexpr (std::is_same_v<T, double>) return false;
    else if constexpr (std::is_same_v<T, Interval>) return true;
    else return is_interval_based<typename T::value_type>();
}
template <class T>
VectorX<T> solve_mass_matrix(const MatrixX<T>& M, const VectorX<T>& b, const std::string& who) {
    if constexpr (is_interval_based<T>()) return solve_preconditioned(M, b, who);
    else return solve_spd(M, b, who);
}
#line 1008 "lit/mechanics.nw"
template <class T> class MechanicalSystem {
public:
    MechanicalSystem(VariableList<T> q, MapChain<T> chain, Frame<T> base, Axis up,
                     T g = param_cast<T>(Interval("9.81")))
        : q_(std::move(q)), chain_(std::move(chain)), base_(std::move(base)), up_(up), g_(std::move(g)) {
        validate();
    }
    int dof() const { return static_cast<int>(q_.size()); }
    const VariableList<T>& variables() const { return q_; }
    const MapChain<T>& chain() const { return chain_; }
    void equations(const VectorX<T>& q, const VectorX<T>& qd, const T& t, MatrixX<T>& M, VectorX<T>& Q);
    MatrixX<T> mass_matrix(const VectorX<T>& q);
    VectorX<T> generalized_forces(const VectorX<T>& q, const VectorX<T>& qd, const T& t);
    VectorX<T> accelerations(const VectorX<T>& q, const VectorX<T>& qd, const T& t);
    VectorX<T> rhs(const VectorX<T>& x, const T& t);
    void kinematics(const VectorX<T>& q, const VectorX<T>& qd, const VectorX<T>& qdd);
private:
    void validate();
    void set_positions(const VectorX<T>& q);
    void run_pass(const VectorX<T>& qd, const VectorX<T>& qdd, bool dynamic, const T& t);
    VariableList<T> q_;
    MapChain<T> chain_;
    Frame<T> base_;
    Axis up_;
    T g_;
    std::vector<Frame<T>> frames_;     // every frame of the chain, base first
};
#line 1046 "lit/mechanics.nw"
template <class T> void MechanicalSystem<T>::validate() {
    const auto& els = chain_.elements();
    std::unordered_map<const void*, std::size_t> frame_driver, var_driver;   // id -> element index
    constexpr std::size_t base_mark = static_cast<std::size_t>(-1);
    frame_driver[base_.id()] = base_mark;
    frames_ = {base_};
    auto who = [&](std::size_t i) { return "verimob::MechanicalSystem: " + describe_element(*els[i], i); };
    for (std::size_t i = 0; i < els.size(); ++i) {
        
#line 1062 "lit/mechanics.nw"
for (const Frame<T>& f : els[i]->inputs())
    if (!frame_driver.count(f.id()))
        throw MechanicsError(who(i) + ": its input, " + f.describe() +
                             ", is driven by no element upstream and is not the base frame");
for (const JointVariable<T>& v : els[i]->variables_read())
    if (!var_driver.count(v.id()))
        throw MechanicsError(who(i) + ": its " + v.describe() + " is driven by no joint upstream");
#line 1055 "lit/mechanics.nw"
        
#line 1072 "lit/mechanics.nw"
for (const Frame<T>& f : els[i]->outputs()) {
    const auto it = frame_driver.find(f.id());
    if (it != frame_driver.end())
        throw MechanicsError(who(i) + ": its output, " + f.describe() + ", is already driven by " +
                             (it->second == base_mark ? std::string("the system as its base frame")
                                                      : describe_element(*els[it->second], it->second)));
    frame_driver[f.id()] = i;
    frames_.push_back(f);
}
for (const JointVariable<T>& v : els[i]->variables_driven()) {
    const auto it = var_driver.find(v.id());
    if (it != var_driver.end())
        throw MechanicsError(who(i) + ": its " + v.describe() + " is already driven by " +
                             describe_element(*els[it->second], it->second));
    var_driver[v.id()] = i;
}
#line 1056 "lit/mechanics.nw"
    }
    
#line 1094 "lit/mechanics.nw"
if (q_.size() == 0) throw MechanicsError("verimob::MechanicalSystem: the variable list is empty");
std::unordered_map<const void*, std::size_t> listed;
for (std::size_t k = 0; k < q_.size(); ++k) {
    JointVariable<T> v = q_[k];
    if (v.name().empty()) v.named("q" + std::to_string(k + 1));
    if (!var_driver.count(v.id()))
        throw MechanicsError("verimob::MechanicalSystem: the variable list names " + v.describe() +
                             " (entry " + std::to_string(k + 1) + "), which no joint of the map chain drives");
    if (!listed.emplace(v.id(), k).second)
        throw MechanicsError("verimob::MechanicalSystem: the variable list names " + v.describe() + " twice");
}
for (const auto& [id, i] : var_driver)
    if (!listed.count(id))
        throw MechanicsError("verimob::MechanicalSystem: " + describe_element(*els[i], i) +
                             " drives a variable that the variable list does not name");
#line 1058 "lit/mechanics.nw"
}
#line 1117 "lit/mechanics.nw"
template <class T> void MechanicalSystem<T>::set_positions(const VectorX<T>& q) {
    for (std::size_t k = 0; k < q_.size(); ++k) q_[k].q() = q(static_cast<Eigen::Index>(k));
    FrameState<T>& K0 = base_.state();
    K0.R = identity3<T>();
    K0.r = zero3<T>();
    for (const auto& e : chain_.elements()) e->position();
}

template <class T>
void MechanicalSystem<T>::run_pass(const VectorX<T>& qd, const VectorX<T>& qdd, bool dynamic, const T& t) {
    for (std::size_t k = 0; k < q_.size(); ++k) {
        VariableState<T>& v = q_[k].state();
        v.qd = qd(static_cast<Eigen::Index>(k));
        v.qdd = qdd(static_cast<Eigen::Index>(k));
        v.applied = T(0.0);
    }
    FrameState<T>& K0 = base_.state();
    K0.omega = K0.v = K0.alpha = zero3<T>();
    K0.a = zero3<T>();
    if (dynamic) K0.a(axis_index(up_)) = g_;        // gravity as an upward base acceleration
    const auto& els = chain_.elements();
    for (const auto& e : els) e->motion();
    for (Frame<T>& f : frames_) { f.state().f = zero3<T>(); f.state().tau = zero3<T>(); }
    const Pass<T> pass{dynamic, &t};
    for (auto it = els.rbegin(); it != els.rend(); ++it) (*it)->force(pass);
}
#line 1150 "lit/mechanics.nw"
template <class T>
void MechanicalSystem<T>::equations(const VectorX<T>& q, const VectorX<T>& qd, const T& t, MatrixX<T>& M,
                                    VectorX<T>& Q) {
    const int n = dof();
    if (q.size() != n || qd.size() != n)
        throw MechanicsError("verimob::MechanicalSystem: expected " + std::to_string(n) + " coordinates, got " +
                             std::to_string(q.size()) + " and " + std::to_string(qd.size()));
    set_positions(q);
    VectorX<T> zero(n), unit(n);
    for (int i = 0; i < n; ++i) zero(i) = T(0.0);
    run_pass(qd, zero, true, t);
    Q.resize(n);
    for (int i = 0; i < n; ++i) Q(i) = q_[static_cast<std::size_t>(i)].state().phi;
    M.resize(n, n);
    for (int j = 0; j < n; ++j) {
        unit = zero; unit(j) = T(1.0);
        run_pass(zero, unit, false, t);
        for (int i = 0; i < n; ++i) M(i, j) = -q_[static_cast<std::size_t>(i)].state().phi;
    }
}
#line 1173 "lit/mechanics.nw"
template <class T> MatrixX<T> MechanicalSystem<T>::mass_matrix(const VectorX<T>& q) {
    MatrixX<T> M; VectorX<T> Q;
    VectorX<T> qd(q.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) qd(i) = T(0.0);
    equations(q, qd, T(0.0), M, Q);
    return M;
}
template <class T>
VectorX<T> MechanicalSystem<T>::generalized_forces(const VectorX<T>& q, const VectorX<T>& qd, const T& t) {
    MatrixX<T> M; VectorX<T> Q;
    equations(q, qd, t, M, Q);
    return Q;
}
template <class T>
VectorX<T> MechanicalSystem<T>::accelerations(const VectorX<T>& q, const VectorX<T>& qd, const T& t) {
    MatrixX<T> M; VectorX<T> Q;
    equations(q, qd, t, M, Q);
    return solve_mass_matrix(M, Q, "verimob::MechanicalSystem");
}
template <class T> VectorX<T> MechanicalSystem<T>::rhs(const VectorX<T>& x, const T& t) {
    const int n = dof();
    if (x.size() != 2 * n)
        throw MechanicsError("verimob::MechanicalSystem: the state has " + std::to_string(x.size()) +
                             " entries, expected " + std::to_string(2 * n));
    const VectorX<T> q = x.head(n), qd = x.tail(n);
    const VectorX<T> qdd = accelerations(q, qd, t);
    VectorX<T> xd(2 * n);
    xd.head(n) = qd;
    xd.tail(n) = qdd;
    return xd;
}
#line 1211 "lit/mechanics.nw"
template <class T>
void MechanicalSystem<T>::kinematics(const VectorX<T>& q, const VectorX<T>& qd, const VectorX<T>& qdd) {
    set_positions(q);
    run_pass(qd, qdd, false, T(0.0));
}
#line 1372 "lit/mechanics.nw"
class ModelCache {
public:
    ModelCache() = default;
    ModelCache(const ModelCache&) {}                          // a copy starts empty
    ModelCache& operator=(const ModelCache&) { map_.clear(); return *this; }
    template <class M, class P> M& get(const P& params) {
        std::shared_ptr<void>& slot = map_[std::type_index(typeid(M))];
        if (!slot) slot = std::make_shared<M>(params);
        return *static_cast<M*>(slot.get());
    }
private:
    std::unordered_map<std::type_index, std::shared_ptr<void>> map_;
};
#line 1399 "lit/mechanics.nw"
template <template <class> class Model, class Params> class ModelFamily {
public:
    explicit ModelFamily(Params p = Params{}) : params_(std::move(p)) {}
    const Params& params() const { return params_; }
    template <class U> Model<U>& model() const { return cache_.template get<Model<U>>(params_); }
    int dof() const { return model<double>().system.dof(); }
    int dim() const { return 2 * dof(); }
    template <class U> VectorX<U> operator()(const VectorX<U>& x, const U& t) const {
        return model<U>().system.rhs(x, t);
    }
    template <class U> MatrixX<U> mass_matrix(const VectorX<U>& q) const {
        return model<U>().system.mass_matrix(q);
    }
    template <class U>
    VectorX<U> generalized_forces(const VectorX<U>& q, const VectorX<U>& qd, const U& t) const {
        return model<U>().system.generalized_forces(q, qd, t);
    }
    std::vector<std::string> state_names() const {
        std::vector<std::string> names;
        for (const auto& v : model<double>().system.variables()) names.push_back(v.name());
        for (const auto& v : model<double>().system.variables()) names.push_back(v.name() + "d");
        return names;
    }
private:
    Params params_;
    mutable ModelCache cache_;
};
#line 1447 "lit/mechanics.nw"
template <class Fn> IVector mean_value_enclosure(const Fn& f, const IVector& box, const Interval& t) {
    const IVector m = mid(box).template cast<Interval>();
    const IVector fm = f(m, t);
    const auto g = [&](const auto& v) {
        using U = typename std::decay_t<decltype(v)>::Scalar;
        return f(v, U(t));
    };
    const auto [naive, J] = value_and_jacobian(g, box);
    const IVector mv = fm + J * (box - m);
    IVector r(box.size());
    for (Eigen::Index i = 0; i < r.size(); ++i) {
        const auto both = intersect(mv(i), naive(i));
        if (!both) throw MechanicsError("verimob::mean_value_enclosure: disjoint enclosures of component " +
                                        std::to_string(i) + " (a bug: both must contain f)");
        r(i) = *both;
    }
    return r;
}
#line 1515 "lit/mechanics.nw"
}  // namespace verimob
