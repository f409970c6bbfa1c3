// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 31 "lit/mechanics.nw"
// verimob/mechanics.hpp — kinetostatic transmission elements and the equations of motion.
#pragma once
#include <concepts>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <unordered_map>
#include <utility>
#include <vector>
#include "verimob/ad.hpp"
#include "verimob/linalg.hpp"
#include "verimob/trace.hpp"

namespace verimob {
// <<Name the coordinate axes>>
#line 420 "lit/mechanics.nw"
enum class Axis { x, y, z };
inline const char* axis_name(Axis a) { return a == Axis::x ? "x" : a == Axis::y ? "y" : "z"; }
inline int axis_index(Axis a) { return static_cast<int>(a); }
// <<Skip the operations with exact zeros>>
#line 443 "lit/mechanics.nw"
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
#line 461 "lit/mechanics.nw"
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
// <<Form dot, cross and matrix products of 3-vectors>>
#line 480 "lit/mechanics.nw"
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
// <<Declare the mechanics error and the check of finite data>>
#line 398 "lit/mechanics.nw"
class MechanicsError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

template <class T> void require_finite(const T& x, const std::string& who, const char* what) {
    if (!is_finite_value(x))
        throw MechanicsError(who + ": the " + what + " must be finite, got " + describe_value(x));
}
template <class T> void require_finite(const Vector3<T>& v, const std::string& who, const char* what) {
    for (int i = 0; i < 3; ++i) require_finite(v(i), who, what);
}
template <class T> void require_finite(const Matrix3<T>& A, const std::string& who, const char* what) {
    for (int i = 0; i < 9; ++i) require_finite(A(i), who, what);
}
// <<Give a frame an identity>>
#line 515 "lit/mechanics.nw"
template <class T> class Frame {
public:
    Frame() : id_(std::make_shared<Identity>()) {}
    explicit Frame(std::string name) : Frame() { id_->name = std::move(name); }
    Frame& named(std::string name) { id_->name = std::move(name); return *this; }
    const std::string& name() const { return id_->name; }
    const void* id() const { return id_.get(); }
    std::string describe() const {
        return id_->name.empty() ? std::string("an unnamed frame") : "frame '" + id_->name + "'";
    }
private:
    struct Identity { std::string name; };
    std::shared_ptr<Identity> id_;
};
// <<Give a joint variable an identity and a kind>>
#line 532 "lit/mechanics.nw"
enum class VariableKind { angular, linear };

template <class T> class JointVariable {
public:
    VariableKind kind() const { return id_->kind; }
    const std::string& name() const { return id_->name; }
    JointVariable& named(std::string name) { id_->name = std::move(name); return *this; }
    const void* id() const { return id_.get(); }
    std::string describe() const {
        return id_->name.empty() ? std::string("an unnamed variable") : "variable '" + id_->name + "'";
    }
protected:
    explicit JointVariable(VariableKind k) : id_(std::make_shared<Identity>()) { id_->kind = k; }
private:
    struct Identity { std::string name; VariableKind kind; };
    std::shared_ptr<Identity> id_;
};
template <class T> struct AngularVariable : JointVariable<T> {
    AngularVariable() : JointVariable<T>(VariableKind::angular) {}
    explicit AngularVariable(std::string name) : AngularVariable() { this->named(std::move(name)); }
};
template <class T> struct LinearVariable : JointVariable<T> {
    LinearVariable() : JointVariable<T>(VariableKind::linear) {}
    explicit LinearVariable(std::string name) : LinearVariable() { this->named(std::move(name)); }
};
// <<Define the states of frames and coordinates>>
#line 575 "lit/mechanics.nw"
template <class T> struct FrameState {
    Matrix3<T> R = identity3<T>();                                    // frame -> K0 coordinates
    Vector3<T> r = zero3<T>();                                        // origin, in K0
    Vector3<T> omega = zero3<T>(), v = zero3<T>();                   // in frame coordinates
    Vector3<T> alpha = zero3<T>(), a = zero3<T>();                   // in frame coordinates
    Vector3<T> f = zero3<T>(), tau = zero3<T>();                     // wrench about the origin
};
template <class T> struct CoordinateState {
    T q = T(0.0), qd = T(0.0), qdd = T(0.0);
    T applied = T(0.0), phi = T(0.0);
    T cos_q = T(1.0), sin_q = T(0.0);                                // set by the driving joint
    Matrix3<T> rot = identity3<T>();                                  // Rot(u, q), general axis only
};
// <<Define the workspace of an evaluation>>
#line 597 "lit/mechanics.nw"
struct Layout {                                  // where each frame and coordinate lives
    std::unordered_map<const void*, int> frame, coordinate;
    std::size_t frames = 0, coordinates = 0;
};

template <class T> class Workspace {
public:
    explicit Workspace(std::shared_ptr<const Layout> layout)
        : layout_(std::move(layout)), frames_(layout_->frames), coordinates_(layout_->coordinates) {}
    FrameState<T>& frame(int slot) { return frames_[static_cast<std::size_t>(slot)]; }
    CoordinateState<T>& coordinate(int slot) { return coordinates_[static_cast<std::size_t>(slot)]; }
    std::vector<FrameState<T>>& frames() { return frames_; }
    const FrameState<T>& operator[](const Frame<T>& f) const { return frames_[slot(layout_->frame, f)]; }
    const CoordinateState<T>& operator[](const JointVariable<T>& v) const {
        return coordinates_[slot(layout_->coordinate, v)];
    }
    CoordinateState<T>& at(const JointVariable<T>& v) { return coordinates_[slot(layout_->coordinate, v)]; }
private:
    template <class H> static std::size_t slot(const std::unordered_map<const void*, int>& m, const H& h) {
        const auto it = m.find(h.id());
        if (it == m.end()) throw MechanicsError("verimob::Workspace: " + h.describe() + " is not part of this system");
        return static_cast<std::size_t>(it->second);
    }
    std::shared_ptr<const Layout> layout_;
    std::vector<FrameState<T>> frames_;
    std::vector<CoordinateState<T>> coordinates_;
};
// <<Declare the three passes of an element>>
#line 644 "lit/mechanics.nw"
template <class T> struct Pass {
    bool applied_forces;    // gravity and force laws act (false: unit-acceleration pass)
    const T* time;
};
struct Slots { std::vector<int> frames, coordinates; };

template <class T> class Element {
public:
    virtual ~Element() = default;
    virtual std::string kind() const = 0;                       // "revolute joint about x", ...
    virtual std::vector<Frame<T>> inputs() const = 0;           // frames it reads
    virtual std::vector<Frame<T>> outputs() const { return {}; }   // frames it drives
    virtual std::vector<JointVariable<T>> variables_read() const { return {}; }
    virtual std::vector<JointVariable<T>> variables_driven() const { return {}; }
    virtual std::vector<JointVariable<T>> variables_solved() const { return {}; }   // fixed by a loop closure
    virtual void position(Workspace<T>&, const Slots&) const {}          // R, r of the outputs
    virtual void motion(Workspace<T>&, const Slots&) const {}            // velocities, accelerations
    virtual void force(Workspace<T>&, const Slots&, const Pass<T>&) const {}   // wrenches back
    std::string label;                                          // the user's name, may be empty
};
// <<Describe an element by its place in the chain>>
#line 667 "lit/mechanics.nw"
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
// <<Declare the joint element>>
#line 690 "lit/mechanics.nw"
template <class T> class JointElement final : public Element<T> {
public:
    JointElement(Frame<T> in, Frame<T> out, JointVariable<T> var, std::optional<Axis> named,
                 Vector3<T> u)
        : in_(std::move(in)), out_(std::move(out)), var_(std::move(var)), named_(named), u_(std::move(u)) {
        
// <<Check that the joint axis is a unit vector>>
#line 734 "lit/mechanics.nw"
require_finite(u_, "verimob::ElementaryJoint (" + kind() + ")", "axis");
const T e = dot(u_, u_) - 1.0;
if (!certainly_positive(T(1e-12) - e) || !certainly_positive(T(1e-12) + e))
    throw MechanicsError("verimob::ElementaryJoint (" + kind() + "): the axis must be a unit vector; |u|^2 = " +
                         describe_value(T(dot(u_, u_))));
#line 696 "lit/mechanics.nw"
    }
    std::string kind() const override {
        return std::string(revolute() ? "revolute" : "prismatic") + " joint about " +
               (named_ ? axis_name(*named_) : "a given axis");
    }
    std::vector<Frame<T>> inputs() const override { return {in_}; }
    std::vector<Frame<T>> outputs() const override { return {out_}; }
    std::vector<JointVariable<T>> variables_driven() const override { return {var_}; }
    const Vector3<T>& axis() const { return u_; }            // in the coordinates of the input frame
    void position(Workspace<T>& ws, const Slots& s) const override {
        position_step(ws.frame(s.frames[0]), ws.frame(s.frames[1]), ws.coordinate(s.coordinates[0]));
    }
    void motion(Workspace<T>& ws, const Slots& s) const override {
        motion_step(ws.frame(s.frames[0]), ws.frame(s.frames[1]), ws.coordinate(s.coordinates[0]));
    }
    void force(Workspace<T>& ws, const Slots& s, const Pass<T>&) const override {
        force_step(ws.frame(s.frames[0]), ws.frame(s.frames[1]), ws.coordinate(s.coordinates[0]));
    }
    // The three passes on given states, for the joints made of several steps.
    void position_step(const FrameState<T>& in, FrameState<T>& out, CoordinateState<T>& c) const;
    void motion_step(const FrameState<T>& in, FrameState<T>& out, const CoordinateState<T>& c) const;
    void force_step(FrameState<T>& in, const FrameState<T>& out, CoordinateState<T>& c) const;
private:
    bool revolute() const { return var_.kind() == VariableKind::angular; }
    
// <<Rotate vectors by the joint rotation>>
#line 771 "lit/mechanics.nw"
Vector3<T> rotate(const CoordinateState<T>& q, const Vector3<T>& v, bool transposed) const {
    if (!named_) return transposed ? mul_transposed(q.rot, v) : mul(q.rot, v);
    const int i = (axis_index(*named_) + 1) % 3, j = (axis_index(*named_) + 2) % 3;
    const T s = transposed ? T(-q.sin_q) : q.sin_q;
    Vector3<T> r = v;
    r(i) = sparse_sub(sparse_mul(q.cos_q, v(i)), sparse_mul(s, v(j)));
    r(j) = sparse_add(sparse_mul(s, v(i)), sparse_mul(q.cos_q, v(j)));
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
#line 721 "lit/mechanics.nw"
    Frame<T> in_, out_;
    JointVariable<T> var_;
    std::optional<Axis> named_;
    Vector3<T> u_;
};
// <<Wrap the joint element in the user's handle>>
#line 745 "lit/mechanics.nw"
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
// <<Transmit the position through a joint>>
#line 796 "lit/mechanics.nw"
template <class T>
void JointElement<T>::position_step(const FrameState<T>& in, FrameState<T>& out, CoordinateState<T>& c) const {
    if (!revolute()) {
        out.R = in.R;
        out.r = add3(in.r, mul(in.R, scale3(u_, c.q)));
        return;
    }
    c.cos_q = cos(c.q);
    c.sin_q = sin(c.q);
    if (!named_) {
        
// <<Form the rotation about a general axis by Rodrigues' formula>>
#line 817 "lit/mechanics.nw"
const T one_c = 1.0 - c.cos_q;
for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) c.rot(a, b) = one_c * u_(a) * u_(b) + (a == b ? c.cos_q : T(0.0));
c.rot(1, 2) -= c.sin_q * u_(0); c.rot(2, 1) += c.sin_q * u_(0);
c.rot(2, 0) -= c.sin_q * u_(1); c.rot(0, 2) += c.sin_q * u_(1);
c.rot(0, 1) -= c.sin_q * u_(2); c.rot(1, 0) += c.sin_q * u_(2);
#line 807 "lit/mechanics.nw"
        out.R = mul(in.R, c.rot);
    } else {
        out.R = in.R;
        for (int k = 0; k < 3; ++k) out.R.row(k) = rotate(c, Vector3<T>(in.R.row(k).transpose()), true).transpose();
    }
    out.r = in.r;
}
// <<Transmit the motion through a joint>>
#line 831 "lit/mechanics.nw"
template <class T>
void JointElement<T>::motion_step(const FrameState<T>& in, FrameState<T>& out, const CoordinateState<T>& c) const {
    const Vector3<T> Uqd = along(zero3<T>(), c.qd);
    if (revolute()) {
        out.omega = rotate(c, along(in.omega, c.qd), true);
        out.alpha = rotate(c, along(add3(in.alpha, cross(in.omega, Uqd)), c.qdd), true);
        out.v = rotate(c, in.v, true);
        out.a = rotate(c, in.a, true);
    } else {
        const Vector3<T> d = along(zero3<T>(), c.q);
        const Vector3<T> w_d = cross(in.omega, d);
        out.omega = in.omega;
        out.alpha = in.alpha;
        out.v = along(add3(in.v, w_d), c.qd);
        out.a = along(add3(add3(in.a, cross(in.alpha, d)),
                           add3(cross(in.omega, w_d), scale3(cross(in.omega, Uqd), T(2.0)))), c.qdd);
    }
}
// <<Transmit the force back through a joint>>
#line 858 "lit/mechanics.nw"
template <class T>
void JointElement<T>::force_step(FrameState<T>& in, const FrameState<T>& out, CoordinateState<T>& c) const {
    if (revolute()) {
        in.f = add3(in.f, rotate(c, out.f, false));
        in.tau = add3(in.tau, rotate(c, out.tau, false));
        c.phi = sparse_add(component(out.tau), c.applied);
    } else {
        const Vector3<T> d = along(zero3<T>(), c.q);
        in.f = add3(in.f, out.f);
        in.tau = add3(in.tau, add3(out.tau, cross(d, out.f)));
        c.phi = sparse_add(component(out.f), c.applied);
    }
}
// <<Declare the link element and its position pass>>
#line 880 "lit/mechanics.nw"
template <class T> class LinkElement final : public Element<T> {
public:
    LinkElement(Frame<T> in, Frame<T> out, Vector3<T> l, std::optional<Matrix3<T>> rot)
        : in_(std::move(in)), out_(std::move(out)), l_(std::move(l)), rot_(std::move(rot)) {
        
// <<Check the offset and the rotation of a link>>
#line 911 "lit/mechanics.nw"
require_finite(l_, "verimob::RigidLink", "offset");
if (rot_) {                                     // columns orthonormal to 1e-12
    require_finite(*rot_, "verimob::RigidLink", "rotation");
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const T e = dot(Vector3<T>(rot_->col(i)), Vector3<T>(rot_->col(j))) - (i == j ? 1.0 : 0.0);
            if (!certainly_positive(T(1e-12) - e) || !certainly_positive(T(1e-12) + e))
                throw MechanicsError("verimob::RigidLink: the rotation is not orthonormal (column " +
                                     std::to_string(i + 1) + " . column " + std::to_string(j + 1) +
                                     " deviates by " + describe_value(e) + ")");
        }
}
#line 885 "lit/mechanics.nw"
    }
    std::string kind() const override { return rot_ ? "rigid link with rotation" : "rigid link"; }
    std::vector<Frame<T>> inputs() const override { return {in_}; }
    std::vector<Frame<T>> outputs() const override { return {out_}; }
    void position(Workspace<T>& ws, const Slots& s) const override {
        position_step(ws.frame(s.frames[0]), ws.frame(s.frames[1]));
    }
    void motion(Workspace<T>& ws, const Slots& s) const override {
        motion_step(ws.frame(s.frames[0]), ws.frame(s.frames[1]));
    }
    void force(Workspace<T>& ws, const Slots& s, const Pass<T>&) const override {
        force_step(ws.frame(s.frames[0]), ws.frame(s.frames[1]));
    }
    void position_step(const FrameState<T>& in, FrameState<T>& out) const {
        out.r = add3(in.r, mul(in.R, l_));
        out.R = rot_ ? mul(in.R, *rot_) : in.R;
    }
    
// <<Transmit the motion and the force through a rigid link>>
#line 944 "lit/mechanics.nw"
void motion_step(const FrameState<T>& in, FrameState<T>& out) const {
    const Vector3<T> w_l = cross(in.omega, l_);
    const Vector3<T> v = add3(in.v, w_l), a = add3(in.a, add3(cross(in.alpha, l_), cross(in.omega, w_l)));
    if (rot_) {
        out.omega = mul_transposed(*rot_, in.omega); out.alpha = mul_transposed(*rot_, in.alpha);
        out.v = mul_transposed(*rot_, v);            out.a = mul_transposed(*rot_, a);
    } else {
        out.omega = in.omega; out.alpha = in.alpha; out.v = v; out.a = a;
    }
}
void force_step(FrameState<T>& in, const FrameState<T>& out) const {
    const Vector3<T> f = rot_ ? mul(*rot_, out.f) : out.f;
    in.f = add3(in.f, f);
    in.tau = add3(in.tau, add3(rot_ ? mul(*rot_, out.tau) : out.tau, cross(l_, f)));
}
#line 903 "lit/mechanics.nw"
private:
    Frame<T> in_, out_;
    Vector3<T> l_;         // offset in input coordinates
    std::optional<Matrix3<T>> rot_;
};
// <<Wrap the link element in the user's handle>>
#line 926 "lit/mechanics.nw"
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
// <<Name a joint axis or give it as a vector>>
#line 1050 "lit/mechanics.nw"
template <class T> struct JointAxis {
    JointAxis(Axis a) : named(a), u(unit3<T>(a)) {}          // implicit: xAxis or a vector may be written
    JointAxis(Vector3<T> v) : u(std::move(v)) {}
    std::string describe() const { return named ? axis_name(*named) : "a given axis"; }
    std::shared_ptr<const JointElement<T>> revolute(Frame<T> in, Frame<T> out, JointVariable<T> q) const {
        return std::make_shared<const JointElement<T>>(std::move(in), std::move(out), std::move(q), named, u);
    }
    std::optional<Axis> named;
    Vector3<T> u;
};
// <<Declare the joint made of elementary steps>>
#line 1071 "lit/mechanics.nw"
template <class T> class StepJointElement final : public Element<T> {
public:
    struct Step {                                           // a revolute step, or else a constant offset
        std::shared_ptr<const JointElement<T>> joint;
        std::shared_ptr<const LinkElement<T>> link;
    };
    StepJointElement(std::string kind, Frame<T> in, Frame<T> out, std::vector<Frame<T>> inner,
                     std::vector<JointVariable<T>> vars, std::vector<Step> steps)
        : kind_(std::move(kind)), in_(std::move(in)), out_(std::move(out)), inner_(std::move(inner)),
          vars_(std::move(vars)), steps_(std::move(steps)) {}
    std::string kind() const override { return kind_; }
    std::vector<Frame<T>> inputs() const override { return {in_}; }
    std::vector<Frame<T>> outputs() const override {
        std::vector<Frame<T>> f = inner_;
        f.push_back(out_);
        return f;
    }
    std::vector<JointVariable<T>> variables_driven() const override { return vars_; }
    
// <<Name the frames in between and the unnamed variables after the joint>>
#line 1137 "lit/mechanics.nw"
void name_parts(const std::string& name) {
    for (std::size_t k = 0; k < inner_.size(); ++k) inner_[k].named(name + ".K" + std::to_string(k + 1));
    for (std::size_t k = 0; k < vars_.size(); ++k)
        if (vars_[k].name().empty()) vars_[k].named(name + ".q" + std::to_string(k + 1));
}
#line 1090 "lit/mechanics.nw"
    
// <<Run the steps of a joint forward and back>>
#line 1105 "lit/mechanics.nw"
void position(Workspace<T>& ws, const Slots& s) const override {
    for (std::size_t k = 0, j = 0; k < steps_.size(); ++k) {
        const FrameState<T>& in = ws.frame(s.frames[k]);
        FrameState<T>& out = ws.frame(s.frames[k + 1]);
        if (steps_[k].joint) steps_[k].joint->position_step(in, out, ws.coordinate(s.coordinates[j++]));
        else steps_[k].link->position_step(in, out);
    }
}
void motion(Workspace<T>& ws, const Slots& s) const override {
    for (std::size_t k = 0, j = 0; k < steps_.size(); ++k) {
        const FrameState<T>& in = ws.frame(s.frames[k]);
        FrameState<T>& out = ws.frame(s.frames[k + 1]);
        if (steps_[k].joint) steps_[k].joint->motion_step(in, out, ws.coordinate(s.coordinates[j++]));
        else steps_[k].link->motion_step(in, out);
    }
}
void force(Workspace<T>& ws, const Slots& s, const Pass<T>&) const override {
    for (std::size_t k = steps_.size(), j = vars_.size(); k-- > 0;) {
        FrameState<T>& in = ws.frame(s.frames[k]);
        const FrameState<T>& out = ws.frame(s.frames[k + 1]);
        if (steps_[k].joint) steps_[k].joint->force_step(in, out, ws.coordinate(s.coordinates[--j]));
        else steps_[k].link->force_step(in, out);
    }
}
#line 1091 "lit/mechanics.nw"
private:
    std::string kind_;
    Frame<T> in_, out_;
    std::vector<Frame<T>> inner_;
    std::vector<JointVariable<T>> vars_;
    std::vector<Step> steps_;
};
// <<Wrap the spherical joint in the user's handle>>
#line 1150 "lit/mechanics.nw"
template <class T> class SphericalJoint {
public:
    SphericalJoint(Frame<T> in, Frame<T> out, AngularVariable<T> a, AngularVariable<T> b, AngularVariable<T> c,
                   Axis first = Axis::x, Axis second = Axis::y, Axis third = Axis::z) {
        const std::string kind = std::string("spherical joint (angles about ") + axis_name(first) + ", " +
                                 axis_name(second) + ", " + axis_name(third) + ")";
        
// <<Check the angles and the axes of a spherical joint>>
#line 1174 "lit/mechanics.nw"
if (a.id() == b.id() || b.id() == c.id() || a.id() == c.id())
    throw MechanicsError("verimob::SphericalJoint (" + kind + "): its three angles must be three different "
                         "variables, got " + a.describe() + ", " + b.describe() + ", " + c.describe());
if (first == second || second == third)
    throw MechanicsError("verimob::SphericalJoint (" + kind + "): successive axes must differ; two turns "
                         "about one axis are one turn");
#line 1157 "lit/mechanics.nw"
        const Frame<T> K1, K2;
        const JointAxis<T> e1(first), e2(second), e3(third);
        e_ = std::make_shared<StepJointElement<T>>(
            kind, in, out, std::vector<Frame<T>>{K1, K2}, std::vector<JointVariable<T>>{a, b, c},
            std::vector<typename StepJointElement<T>::Step>{{e1.revolute(in, K1, a), nullptr},
                                                            {e2.revolute(K1, K2, b), nullptr},
                                                            {e3.revolute(K2, out, c), nullptr}});
    }
    SphericalJoint& named(std::string name) { e_->name_parts(name); e_->label = std::move(name); return *this; }
    std::shared_ptr<Element<T>> element() const { return e_; }
    std::vector<JointVariable<T>> variables() const { return e_->variables_driven(); }
private:
    std::shared_ptr<StepJointElement<T>> e_;
};
// <<Wrap the double-revolute joint in the user's handle>>
#line 1187 "lit/mechanics.nw"
template <class T> class DoubleRevoluteJoint {
public:
    DoubleRevoluteJoint(Frame<T> in, Frame<T> out, AngularVariable<T> q1, JointAxis<T> u1, AngularVariable<T> q2,
                        JointAxis<T> u2)
        : e_(make(std::move(in), std::move(out), q1, u1, q2, u2, std::nullopt)) {}
    DoubleRevoluteJoint(Frame<T> in, Frame<T> out, AngularVariable<T> q1, JointAxis<T> u1, AngularVariable<T> q2,
                        JointAxis<T> u2, Vector3<T> offset)
        : e_(make(std::move(in), std::move(out), q1, u1, q2, u2, std::move(offset))) {}
    DoubleRevoluteJoint& named(std::string name) { e_->name_parts(name); e_->label = std::move(name); return *this; }
    std::shared_ptr<Element<T>> element() const { return e_; }
    std::vector<JointVariable<T>> variables() const { return e_->variables_driven(); }
private:
    static std::shared_ptr<StepJointElement<T>> make(Frame<T> in, Frame<T> out, const AngularVariable<T>& q1,
                                                     const JointAxis<T>& u1, const AngularVariable<T>& q2,
                                                     const JointAxis<T>& u2, std::optional<Vector3<T>> offset);
    std::shared_ptr<StepJointElement<T>> e_;
};
// <<Build the steps of a double-revolute joint>>
#line 1207 "lit/mechanics.nw"
template <class T>
std::shared_ptr<StepJointElement<T>> DoubleRevoluteJoint<T>::make(Frame<T> in, Frame<T> out,
        const AngularVariable<T>& q1, const JointAxis<T>& u1, const AngularVariable<T>& q2, const JointAxis<T>& u2,
        std::optional<Vector3<T>> offset) {
    const std::string who = "verimob::DoubleRevoluteJoint (about " + u1.describe() + " and " + u2.describe() + ")";
    
// <<Check the variables and the axes of a double-revolute joint>>
#line 1233 "lit/mechanics.nw"
if (q1.id() == q2.id())
    throw MechanicsError(who + ": its two angles must be two different variables, got " + q1.describe() + " twice");
const auto revolute = [&](const JointAxis<T>& u, const Frame<T>& from, const Frame<T>& to,
                          const AngularVariable<T>& q, const char* which) {
    try {
        return u.revolute(from, to, q);
    } catch (const MechanicsError& e) {
        throw MechanicsError(who + ", " + which + " axis: " + e.what());
    }
};
if (!offset) {
    const Vector3<T> n = cross(u1.u, u2.u);
    if (certainly_positive(T(1e-24) - dot(n, n)))
        throw MechanicsError(who + ": without an offset the two axes must not be parallel; the two turns "
                             "would add up to one");
}
#line 1213 "lit/mechanics.nw"
    using Step = typename StepJointElement<T>::Step;
    const Frame<T> A, B;
    std::vector<Frame<T>> inner{A};
    std::vector<Step> steps{{revolute(u1, in, A, q1, "first"), nullptr}};
    if (offset) {
        require_finite(*offset, who, "offset");
        steps.push_back({nullptr, std::make_shared<const LinkElement<T>>(A, B, *offset, std::nullopt)});
        inner.push_back(B);
    }
    steps.push_back({revolute(u2, inner.back(), out, q2, "second"), nullptr});
    const char* kind = offset ? "double revolute joint with offset" : "double revolute joint";
    return std::make_shared<StepJointElement<T>>(kind, in, out, inner, std::vector<JointVariable<T>>{q1, q2}, steps);
}
// <<Find a principal minor that is certainly negative>>
#line 1303 "lit/mechanics.nw"
// The name and value of a principal minor of A that is certainly negative, if any.
template <class T> std::optional<std::string> negative_principal_minor(const Matrix3<T>& A) {
    auto minor2 = [&](int i, int j) { return A(i, i) * A(j, j) - A(i, j) * A(j, i); };
    const T det = A(0, 0) * minor2(1, 2) - A(0, 1) * (A(1, 0) * A(2, 2) - A(1, 2) * A(2, 0)) +
                  A(0, 2) * (A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0));
    const std::pair<std::string, T> minors[] = {
        {"(1)", A(0, 0)}, {"(2)", A(1, 1)}, {"(3)", A(2, 2)}, {"(1,2)", minor2(0, 1)},
        {"(1,3)", minor2(0, 2)}, {"(2,3)", minor2(1, 2)}, {"(1,2,3)", det}};
    for (const auto& [name, value] : minors)
        if (certainly_positive(-value)) return name + " = " + describe_value(value);
    return std::nullopt;
}
// <<Declare the mass body>>
#line 1260 "lit/mechanics.nw"
template <class T> class MassBody final : public Element<T> {
public:
    MassBody(Frame<T> K, T m, Vector3<T> c, std::optional<Matrix3<T>> I)
        : K_(std::move(K)), m_(std::move(m)), c_(std::move(c)), I_(std::move(I)) {
        const std::string who = "verimob::MassElement (" + kind() + " at " + K_.describe() + ")";
        
// <<Check the mass and the centre of mass>>
#line 1281 "lit/mechanics.nw"
require_finite(m_, who, "mass");
if (!certainly_positive(m_))
    throw MechanicsError(who + ": the mass must be certainly positive, got m = " + describe_value(m_));
require_finite(c_, who, "centre of mass");
#line 1266 "lit/mechanics.nw"
        if (I_) check_inertia(*I_, who);
    }
    std::string kind() const override { return I_ ? "rigid body" : "point mass"; }
    std::vector<Frame<T>> inputs() const override { return {K_}; }
    void force(Workspace<T>& ws, const Slots& s, const Pass<T>&) const override;
private:
    static void check_inertia(const Matrix3<T>& J, const std::string& who);
    Frame<T> K_;
    T m_;
    Vector3<T> c_;
    std::optional<Matrix3<T>> I_;
};
// <<Wrap the mass body in the user's handle>>
#line 1360 "lit/mechanics.nw"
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
// <<Check that a tensor is an inertia tensor>>
#line 1318 "lit/mechanics.nw"
template <class T> void MassBody<T>::check_inertia(const Matrix3<T>& J, const std::string& who) {
    require_finite(J, who, "inertia tensor");
    T scale(1.0);                                        // 1 + |J|_F^2: non-negative in every arithmetic
    for (int i = 0; i < 9; ++i) scale = scale + sqr(J(i));
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < i; ++j) {
            const T asym = J(i, j) - J(j, i);
            if (!certainly_positive(T(1e-12) * scale - asym) || !certainly_positive(T(1e-12) * scale + asym))
                throw MechanicsError(who + ": the inertia tensor is not symmetric (entries " + std::to_string(i + 1) +
                                     "," + std::to_string(j + 1) + " and " + std::to_string(j + 1) + "," +
                                     std::to_string(i + 1) + " differ)");
        }
    if (const auto bad = negative_principal_minor(J))
        throw MechanicsError(who + ": the inertia tensor is not positive semidefinite (principal minor " + *bad + ")");
    Matrix3<T> sigma = -J;
    const T half_trace = 0.5 * (J(0, 0) + J(1, 1) + J(2, 2));
    for (int i = 0; i < 3; ++i) sigma(i, i) = sigma(i, i) + half_trace;
    if (const auto bad = negative_principal_minor(sigma))
        throw MechanicsError(who + ": the principal moments violate the triangle inequality "
                                   "(I_j + I_k >= I_i; principal minor " + *bad + " of tr(I)/2 E - I)");
}
// <<Add the inertia force of a mass element>>
#line 1349 "lit/mechanics.nw"
template <class T> void MassBody<T>::force(Workspace<T>& ws, const Slots& s, const Pass<T>&) const {
    FrameState<T>& K = ws.frame(s.frames[0]);
    const Vector3<T> w_c = cross(K.omega, c_);
    const Vector3<T> F = scale3(add3(K.a, add3(cross(K.alpha, c_), cross(K.omega, w_c))), T(-m_));
    K.f = add3(K.f, F);
    K.tau = add3(K.tau, cross(c_, F));
    if (I_) K.tau = sub3(K.tau, add3(mul(*I_, K.alpha), cross(K.omega, mul(*I_, K.omega))));
}
// <<Declare the spring--damper element>>
#line 1386 "lit/mechanics.nw"
template <class T> class SpringDamperElement final : public Element<T> {
public:
    SpringDamperElement(Frame<T> A, Frame<T> B, T k, T l0, T d)
        : A_(std::move(A)), B_(std::move(B)), k_(std::move(k)), l0_(std::move(l0)), d_(std::move(d)) {
        require_finite(k_, "verimob::SpringDamper", "stiffness");
        require_finite(l0_, "verimob::SpringDamper", "rest length");
        require_finite(d_, "verimob::SpringDamper", "damping");
    }
    std::string kind() const override { return "spring-damper"; }
    std::vector<Frame<T>> inputs() const override { return {A_, B_}; }
    void force(Workspace<T>& ws, const Slots& s, const Pass<T>& pass) const override {
        if (!pass.applied_forces) return;
        
// <<Pull the two frames together along their line>>
#line 1407 "lit/mechanics.nw"
FrameState<T>& A = ws.frame(s.frames[0]);
FrameState<T>& B = ws.frame(s.frames[1]);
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
#line 1399 "lit/mechanics.nw"
    }
private:
    Frame<T> A_, B_;
    T k_, l0_, d_;
};
// <<Wrap the spring--damper element in the user's handle>>
#line 1422 "lit/mechanics.nw"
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
// <<Declare the joint force element and its handle>>
#line 1442 "lit/mechanics.nw"
template <class T> class JointForceElement final : public Element<T> {
public:
    using Law = std::function<T(const T& q, const T& qd, const T& t)>;
    JointForceElement(JointVariable<T> var, Law law) : var_(std::move(var)), law_(std::move(law)) {}
    std::string kind() const override { return "joint force"; }
    std::vector<Frame<T>> inputs() const override { return {}; }
    std::vector<JointVariable<T>> variables_read() const override { return {var_}; }
    void force(Workspace<T>& ws, const Slots& s, const Pass<T>& pass) const override {
        if (!pass.applied_forces) return;
        CoordinateState<T>& c = ws.coordinate(s.coordinates[0]);
        c.applied += law_(c.q, c.qd, *pass.time);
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
// <<Declare the point force element>>
#line 1498 "lit/mechanics.nw"
template <class T> class PointForceElement final : public Element<T> {
public:
    PointForceElement(Frame<T> K, Vector3<T> force, std::optional<Vector3<T>> moment)
        : K_(std::move(K)), F_(std::move(force)), N_(std::move(moment)) {
        const std::string who = "verimob::PointForce (at " + K_.describe() + ")";
        require_finite(F_, who, "force");
        if (N_) require_finite(*N_, who, "moment");
    }
    std::string kind() const override { return N_ ? "point force and moment" : "point force"; }
    std::vector<Frame<T>> inputs() const override { return {K_}; }
    void force(Workspace<T>& ws, const Slots& s, const Pass<T>& pass) const override {
        if (!pass.applied_forces) return;
        FrameState<T>& K = ws.frame(s.frames[0]);
        K.f = add3(K.f, mul_transposed(K.R, F_));                      // K0 -> frame coordinates
        if (N_) K.tau = add3(K.tau, mul_transposed(K.R, *N_));
    }
private:
    Frame<T> K_;
    Vector3<T> F_;                      // in K0 coordinates
    std::optional<Vector3<T>> N_;       // in K0 coordinates
};
// <<Wrap the point force element in the user's handle>>
#line 1522 "lit/mechanics.nw"
template <class T> class PointForce {
public:
    PointForce(Frame<T> K, Vector3<T> force_in_K0)
        : e_(std::make_shared<PointForceElement<T>>(std::move(K), std::move(force_in_K0), std::nullopt)) {}
    PointForce(Frame<T> K, Vector3<T> force_in_K0, Vector3<T> moment_in_K0)
        : e_(std::make_shared<PointForceElement<T>>(std::move(K), std::move(force_in_K0),
                                                    std::move(moment_in_K0))) {}
    PointForce& named(std::string name) { e_->label = std::move(name); return *this; }
    std::shared_ptr<Element<T>> element() const { return e_; }
private:
    std::shared_ptr<PointForceElement<T>> e_;
};
// <<Define the map chain and the variable list>>
#line 1543 "lit/mechanics.nw"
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
// <<Define the mechanical system>>
#line 1583 "lit/mechanics.nw"
template <class T> class MechanicalSystem {
public:
    MechanicalSystem(VariableList<T> q, MapChain<T> chain, Frame<T> base, Axis up,
                     T g = param_cast<T>(Interval("9.81")))
        : q_(std::move(q)), chain_(std::move(chain)), base_(std::move(base)), up_(up), g_(std::move(g)) {
        require_finite(g_, "verimob::MechanicalSystem", "gravity g");
        validate();
    }
    int dof() const { return static_cast<int>(q_.size()); }
    const VariableList<T>& variables() const { return q_; }
    const MapChain<T>& chain() const { return chain_; }
    Workspace<T> workspace() const { return Workspace<T>(layout_); }
    const Frame<T>& frame_named(std::string_view name) const {      // a frame of the chain, by name
        for (const Frame<T>& f : frames_)
            if (f.name() == name) return f;
        throw MechanicsError("verimob::MechanicalSystem: no frame named '" + std::string(name) + "'");
    }
    
// <<Declare the evaluations of a mechanical system>>
#line 1624 "lit/mechanics.nw"
void equations(Workspace<T>& ws, const VectorX<T>& q, const VectorX<T>& qd, const T& t, MatrixX<T>& M,
               VectorX<T>& Q) const;
void equations(const VectorX<T>& q, const VectorX<T>& qd, const T& t, MatrixX<T>& M, VectorX<T>& Q) const {
    Workspace<T> ws = workspace();
    equations(ws, q, qd, t, M, Q);
}
MatrixX<T> mass_matrix(const VectorX<T>& q) const;
VectorX<T> generalized_forces(const VectorX<T>& q, const VectorX<T>& qd, const T& t) const;
VectorX<T> inverse_dynamics(Workspace<T>& ws, const VectorX<T>& q, const VectorX<T>& qd, const VectorX<T>& qdd,
                            const T& t) const;
VectorX<T> accelerations(const VectorX<T>& q, const VectorX<T>& qd, const T& t) const;
VectorX<T> rhs(const VectorX<T>& x, const T& t) const;
Workspace<T> kinematics(const VectorX<T>& q, const VectorX<T>& qd, const VectorX<T>& qdd) const;
#line 1601 "lit/mechanics.nw"
private:
    void validate();
    void check_state(const VectorX<T>& q, const VectorX<T>& qd, const T& t) const;
    void set_positions(Workspace<T>& ws, const VectorX<T>& q) const;
    void run_pass(Workspace<T>& ws, const VectorX<T>& qd, const VectorX<T>& qdd, bool dynamic, const T& t) const;
    VariableList<T> q_;
    MapChain<T> chain_;
    Frame<T> base_;
    Axis up_;
    T g_;
    std::shared_ptr<const Layout> layout_;
    std::vector<Slots> slots_;          // per element of the chain
    std::vector<int> listed_;           // coordinate slot of entry k of the variable list
    std::vector<Frame<T>> frames_;      // every frame, base first, in the order of their slots
};
// <<Check the model of a mechanical system>>
#line 1650 "lit/mechanics.nw"
template <class T> void MechanicalSystem<T>::validate() {
    const auto& els = chain_.elements();
    std::unordered_map<const void*, std::size_t> frame_driver, var_driver, solved_by;   // id -> element index
    constexpr std::size_t base_mark = static_cast<std::size_t>(-1);
    auto layout = std::make_shared<Layout>();
    frame_driver[base_.id()] = base_mark;
    layout->frame[base_.id()] = 0;
    frames_ = {base_};
    auto who = [&](std::size_t i) { return "verimob::MechanicalSystem: " + describe_element(*els[i], i); };
    for (std::size_t i = 0; i < els.size(); ++i) {
        Slots slots;
        
// <<Check the inputs of element i>>
#line 1673 "lit/mechanics.nw"
for (const Frame<T>& f : els[i]->inputs()) {
    if (!frame_driver.count(f.id()))
        throw MechanicsError(who(i) + ": its input, " + f.describe() +
                             ", is driven by no element upstream and is not the base frame");
    slots.frames.push_back(layout->frame.at(f.id()));
}
for (const JointVariable<T>& v : els[i]->variables_read()) {
    if (!var_driver.count(v.id()))
        throw MechanicsError(who(i) + ": its " + v.describe() + " is driven by no joint upstream");
    slots.coordinates.push_back(layout->coordinate.at(v.id()));
}
#line 1662 "lit/mechanics.nw"
        
// <<Check the outputs of element i>>
#line 1687 "lit/mechanics.nw"
for (const Frame<T>& f : els[i]->outputs()) {
    const auto it = frame_driver.find(f.id());
    if (it != frame_driver.end())
        throw MechanicsError(who(i) + ": its output, " + f.describe() + ", is already driven by " +
                             (it->second == base_mark ? std::string("the system as its base frame")
                                                      : describe_element(*els[it->second], it->second)));
    frame_driver[f.id()] = i;
    const int slot = static_cast<int>(layout->frame.size());
    layout->frame[f.id()] = slot;
    slots.frames.push_back(slot);
    frames_.push_back(f);
}
std::vector<JointVariable<T>> driven = els[i]->variables_driven();
for (const JointVariable<T>& v : els[i]->variables_solved()) {
    driven.push_back(v);
    solved_by[v.id()] = i;
}
for (const JointVariable<T>& v : driven) {
    const auto it = var_driver.find(v.id());
    if (it != var_driver.end())
        throw MechanicsError(who(i) + ": its " + v.describe() + " is already driven by " +
                             describe_element(*els[it->second], it->second));
    var_driver[v.id()] = i;
    const int slot = static_cast<int>(layout->coordinate.size());
    layout->coordinate[v.id()] = slot;
    slots.coordinates.push_back(slot);
}
#line 1663 "lit/mechanics.nw"
        slots_.push_back(std::move(slots));
    }
    
// <<Check the variable list against the driven variables>>
#line 1720 "lit/mechanics.nw"
if (q_.size() == 0) throw MechanicsError("verimob::MechanicalSystem: the variable list is empty");
std::unordered_map<const void*, std::size_t> listed;
for (std::size_t k = 0; k < q_.size(); ++k) {
    JointVariable<T> v = q_[k];
    if (v.name().empty()) v.named("q" + std::to_string(k + 1));
    if (!var_driver.count(v.id()))
        throw MechanicsError("verimob::MechanicalSystem: the variable list names " + v.describe() +
                             " (entry " + std::to_string(k + 1) + "), which no joint of the map chain drives");
    if (const auto s = solved_by.find(v.id()); s != solved_by.end())
        throw MechanicsError("verimob::MechanicalSystem: the variable list names " + v.describe() + " (entry " +
                             std::to_string(k + 1) + "), which " + describe_element(*els[s->second], s->second) +
                             " solves from a loop closure; list the independent coordinates only");
    if (!listed.emplace(v.id(), k).second)
        throw MechanicsError("verimob::MechanicalSystem: the variable list names " + v.describe() + " twice");
    listed_.push_back(layout->coordinate.at(v.id()));
}
for (std::size_t i = 0; i < els.size(); ++i)              // in chain order, naming the variable
    for (const JointVariable<T>& v : els[i]->variables_driven())
        if (!listed.count(v.id()) && !solved_by.count(v.id()))
            throw MechanicsError("verimob::MechanicalSystem: " + describe_element(*els[i], i) + " drives " +
                                 v.describe() + ", which the variable list does not name");
#line 1666 "lit/mechanics.nw"
    layout->frames = layout->frame.size();
    layout->coordinates = layout->coordinate.size();
    layout_ = std::move(layout);
}
// <<Set the coordinates and run the position pass>>
#line 1749 "lit/mechanics.nw"
template <class T> void MechanicalSystem<T>::set_positions(Workspace<T>& ws, const VectorX<T>& q) const {
    for (std::size_t k = 0; k < listed_.size(); ++k) ws.coordinate(listed_[k]).q = q(static_cast<Eigen::Index>(k));
    FrameState<T>& K0 = ws.frame(0);
    K0.R = identity3<T>();
    K0.r = zero3<T>();
    const auto& els = chain_.elements();
    for (std::size_t i = 0; i < els.size(); ++i) els[i]->position(ws, slots_[i]);
}
// <<Run one motion pass and one force pass>>
#line 1760 "lit/mechanics.nw"
template <class T>
void MechanicalSystem<T>::run_pass(Workspace<T>& ws, const VectorX<T>& qd, const VectorX<T>& qdd, bool dynamic,
                                   const T& t) const {
    for (std::size_t k = 0; k < listed_.size(); ++k) {
        CoordinateState<T>& c = ws.coordinate(listed_[k]);
        c.qd = qd(static_cast<Eigen::Index>(k));
        c.qdd = qdd(static_cast<Eigen::Index>(k));
        c.applied = T(0.0);
    }
    FrameState<T>& K0 = ws.frame(0);
    K0.omega = K0.v = K0.alpha = zero3<T>();
    K0.a = zero3<T>();
    if (dynamic) K0.a(axis_index(up_)) = g_;        // gravity as an upward base acceleration
    const auto& els = chain_.elements();
    for (std::size_t i = 0; i < els.size(); ++i) els[i]->motion(ws, slots_[i]);
    for (FrameState<T>& f : ws.frames()) { f.f = zero3<T>(); f.tau = zero3<T>(); }
    const Pass<T> pass{dynamic, &t};
    for (std::size_t i = els.size(); i-- > 0;) els[i]->force(ws, slots_[i], pass);
}
// <<Assemble the mass matrix and the generalised forces>>
#line 1787 "lit/mechanics.nw"
template <class T>
void MechanicalSystem<T>::equations(Workspace<T>& ws, const VectorX<T>& q, const VectorX<T>& qd, const T& t,
                                    MatrixX<T>& M, VectorX<T>& Q) const {
    const int n = dof();
    check_state(q, qd, t);
    set_positions(ws, q);
    VectorX<T> zero(n), unit(n);
    for (int i = 0; i < n; ++i) zero(i) = T(0.0);
    run_pass(ws, qd, zero, true, t);
    Q.resize(n);
    for (int i = 0; i < n; ++i) Q(i) = ws.coordinate(listed_[static_cast<std::size_t>(i)]).phi;
    M.resize(n, n);
    for (int j = 0; j < n; ++j) {
        unit = zero; unit(j) = T(1.0);
        run_pass(ws, zero, unit, false, t);
        for (int i = 0; i < n; ++i) M(i, j) = -ws.coordinate(listed_[static_cast<std::size_t>(i)]).phi;
    }
}
// <<Check the state of an evaluation>>
#line 1808 "lit/mechanics.nw"
template <class T>
void MechanicalSystem<T>::check_state(const VectorX<T>& q, const VectorX<T>& qd, const T& t) const {
    const int n = dof();
    if (q.size() != n || qd.size() != n)
        throw MechanicsError("verimob::MechanicalSystem: expected " + std::to_string(n) + " coordinates, got " +
                             std::to_string(q.size()) + " and " + std::to_string(qd.size()));
    for (int i = 0; i < 2 * n; ++i) {
        const T& v = i < n ? q(i) : qd(i - n);
        if (!is_finite_value(v))
            throw MechanicsError("verimob::MechanicalSystem: state entry " + std::to_string(i + 1) + " (" +
                                 q_[static_cast<std::size_t>(i % n)].name() + (i < n ? "" : "d") +
                                 ") is not finite: " + describe_value(v));
    }
    if (!is_finite_value(t))
        throw MechanicsError("verimob::MechanicalSystem: the time is not finite: " + describe_value(t));
}
// <<Evaluate the mass matrix, the forces and the accelerations alone>>
#line 1837 "lit/mechanics.nw"
template <class T> MatrixX<T> MechanicalSystem<T>::mass_matrix(const VectorX<T>& q) const {
    MatrixX<T> M; VectorX<T> Q;
    VectorX<T> qd(q.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) qd(i) = T(0.0);
    equations(q, qd, T(0.0), M, Q);
    return M;
}
template <class T>
VectorX<T> MechanicalSystem<T>::generalized_forces(const VectorX<T>& q, const VectorX<T>& qd, const T& t) const {
    const int n = dof();                               // one dynamic pass: the columns of M are not needed
    check_state(q, qd, t);
    Workspace<T> ws = workspace();
    set_positions(ws, q);
    VectorX<T> zero(n), Q(n);
    for (int i = 0; i < n; ++i) zero(i) = T(0.0);
    run_pass(ws, qd, zero, true, t);
    for (int i = 0; i < n; ++i) Q(i) = ws.coordinate(listed_[static_cast<std::size_t>(i)]).phi;
    return Q;
}
template <class T>
VectorX<T> MechanicalSystem<T>::inverse_dynamics(Workspace<T>& ws, const VectorX<T>& q, const VectorX<T>& qd,
                                                 const VectorX<T>& qdd, const T& t) const {
    const int n = dof();                               // M(q) qdd - Q(q, qd, t), one dynamic pass
    check_state(q, qd, t);
    if (qdd.size() != n)
        throw MechanicsError("verimob::MechanicalSystem::inverse_dynamics: expected " + std::to_string(n) +
                             " accelerations, got " + std::to_string(qdd.size()));
    set_positions(ws, q);
    run_pass(ws, qd, qdd, true, t);
    VectorX<T> r(n);
    for (int i = 0; i < n; ++i) r(i) = -ws.coordinate(listed_[static_cast<std::size_t>(i)]).phi;
    return r;
}
template <class T>
VectorX<T> MechanicalSystem<T>::accelerations(const VectorX<T>& q, const VectorX<T>& qd, const T& t) const {
    MatrixX<T> M; VectorX<T> Q;
    equations(q, qd, t, M, Q);
    try {
        return solve_symmetric(M, Q, "verimob::MechanicalSystem", "mass matrix");
    } catch (const LinearSystemError& e) {             // a singular model is a mechanics error
        throw MechanicsError(e.what());
    }
}
// <<Evaluate the state-space right-hand side>>
#line 1883 "lit/mechanics.nw"
template <class T> VectorX<T> MechanicalSystem<T>::rhs(const VectorX<T>& x, const T& t) const {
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
// <<Run the kinematic passes alone>>
#line 1903 "lit/mechanics.nw"
template <class T>
Workspace<T> MechanicalSystem<T>::kinematics(const VectorX<T>& q, const VectorX<T>& qd,
                                             const VectorX<T>& qdd) const {
    Workspace<T> ws = workspace();
    check_state(q, qd, T(0.0));
    set_positions(ws, q);
    run_pass(ws, qd, qdd, false, T(0.0));
    return ws;
}
// <<Cache one model per arithmetic>>
#line 1940 "lit/mechanics.nw"
class ModelCache {
public:
    template <class M, class P> const M& get(const P& params) {
        const std::lock_guard<std::mutex> lock(mutex_);
        std::shared_ptr<const void>& slot = models_[std::type_index(typeid(M))];
        if (!slot) slot = std::make_shared<const M>(params);
        return *static_cast<const M*>(slot.get());
    }
private:
    std::mutex mutex_;
    std::unordered_map<std::type_index, std::shared_ptr<const void>> models_;
};
// <<Define the model family>>
#line 1962 "lit/mechanics.nw"
template <template <class> class Model, class Params> class ModelFamily {
public:
    explicit ModelFamily(Params p = Params{}, Evaluation e = Evaluation::traced)
        : params_(std::move(p)), cache_(std::make_shared<ModelCache>()),
          trace_(std::make_shared<FamilyTrace>(e == Evaluation::traced && traceable_model<Model>)) {}
    const Params& params() const { return params_; }
    template <class U> const Model<U>& model() const { return cache_->template get<Model<U>>(params_); }
    int dof() const { return model<double>().system.dof(); }
    int dim() const { return 2 * dof(); }
    template <class U> VectorX<U> operator()(const VectorX<U>& x, const U& t) const {
        if (std::optional<VectorX<U>> y = trace_->template evaluate<Model>(params_, x, t)) return std::move(*y);
        return model<U>().system.rhs(x, t);
    }
    ModelFamily untraced() const { return ModelFamily(params_, Evaluation::untraced); }
    const FamilyTrace& trace() const noexcept { return *trace_; }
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
    std::shared_ptr<ModelCache> cache_;
    std::shared_ptr<FamilyTrace> trace_;
};
// <<Enclose f over a box by the mean-value form>>
#line 2018 "lit/mechanics.nw"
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
        require_invariant(both.has_value(), "verimob::mean_value_enclosure",
                          "the mean-value and the naive enclosure of f intersect");
        r(i) = *both;
    }
    return r;
}
#line 96 "lit/mechanics.nw"
}  // namespace verimob
