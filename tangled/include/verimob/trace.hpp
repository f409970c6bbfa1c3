// Tangled from lit/trace.nw by notangle; do not edit: edit lit/trace.nw and run make tangle.
#line 46 "lit/trace.nw"
// verimob/trace.hpp — the element model recorded once as a flat tape and replayed in any arithmetic.
#pragma once
#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <source_location>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>
#include "verimob/interval.hpp"
#include "verimob/linalg.hpp"

namespace verimob {
// <<Name the operations of a trace>>
#line 182 "lit/trace.nw"
enum class TraceOp : unsigned char {
    input, constant, add, sub, mul, div, neg, sqr, sqrt, exp, log, sin, cos, sin_cos, cos_of_pair,
    tan, atan, asin, acos, pow_int, pow, guard_positive, guard_finite, solve, solve_part,
    solve_for_intervals, meet
};
inline bool is_binary(TraceOp op) {
    return op == TraceOp::add || op == TraceOp::sub || op == TraceOp::mul || op == TraceOp::div ||
           op == TraceOp::pow;
}
struct TraceNode {
    TraceOp op;
    int a = -1, b = -1;      // operands: earlier nodes
    int k = 0;               // input index, constant index, integer exponent or guard index
};
// <<Name the operations of a trace>>
#line 209 "lit/trace.nw"
struct TraceConstant {
    Interval enclosure;      // encloses the real constant: for enclosure replays
    double value;            // what the floating-point model computes: for the other replays
};
struct TraceBlock {          // the operands of a linear solve: the n x n matrix by columns, then b
    int n;
    std::vector<int> operands;
    std::string who, what;
};
struct TraceGuard {
    TraceOp test;            // guard_positive or guard_finite
    bool expected;           // the answer at the trace point
    std::string where;       // the question, and where the library asked it
};
// <<Declare the errors of a trace>>
#line 226 "lit/trace.nw"
class TraceError : public std::logic_error {              // misuse: the trace cannot be made or replayed
public:
    using std::logic_error::logic_error;
};
class TraceBranchError : public std::domain_error {       // a guard failed: the state leaves the trace
public:
    using std::domain_error::domain_error;
};
// <<Apply one operation of a trace in an arithmetic>>
#line 243 "lit/trace.nw"
inline Interval meet_enclosures(const Interval& a, const Interval& b) {
    const std::optional<Interval> m = intersect(a, b);
    if (!m) throw TraceError("verimob::Trace: two enclosures of one value are disjoint: " + describe_value(a) +
                             " and " + describe_value(b) + " (an enclosure is not one)");
    return *m;
}
template <class U> U trace_apply(TraceOp op, const U& a, const U& b, int k) {
    switch (op) {
    case TraceOp::add: return a + b;
    case TraceOp::sub: return a - b;
    case TraceOp::mul: return a * b;
    case TraceOp::div: return a / b;
    case TraceOp::neg: return -a;
    case TraceOp::sqr: return sqr(a);
    case TraceOp::sqrt: return sqrt(a);
    case TraceOp::exp: return exp(a);
    case TraceOp::log: return log(a);
    case TraceOp::sin: case TraceOp::sin_cos: return sin(a);
    case TraceOp::cos: case TraceOp::cos_of_pair: return cos(a);
    case TraceOp::tan: return tan(a);
    case TraceOp::atan: return atan(a);
    case TraceOp::asin: return asin(a);
    case TraceOp::acos: return acos(a);
    case TraceOp::pow_int: return pow(a, k);
    case TraceOp::pow: return pow(a, b);
    default: throw TraceError("verimob::trace_apply: not an arithmetic operation");
    }
}
// <<Define the recording scalar>>
#line 283 "lit/trace.nw"
class TraceRecorder;
class Traced;
Traced trace_record(TraceOp op, const Traced& a, const Traced& b, int k = 0);
bool trace_decide(TraceOp test, const Traced& a, std::string where);
class Traced {
public:
    Traced() = default;                                   // the literal 0
    Traced(double c) : v_(c) {}                           // NOLINT: a literal, taped on first use
    int node() const noexcept { return id_; }             // -1 for a literal not yet on the tape
    double value() const noexcept { return v_; }          // the value at the trace point
    Traced& operator+=(const Traced& b) { return *this = *this + b; }
    Traced& operator-=(const Traced& b) { return *this = *this - b; }
    Traced& operator*=(const Traced& b) { return *this = *this * b; }
    Traced& operator/=(const Traced& b) { return *this = *this / b; }
    
// <<Declare the operations of Traced as hidden friends>>
#line 315 "lit/trace.nw"
friend Traced operator+(const Traced& a, const Traced& b) { return trace_record(TraceOp::add, a, b); }
friend Traced operator-(const Traced& a, const Traced& b) { return trace_record(TraceOp::sub, a, b); }
friend Traced operator*(const Traced& a, const Traced& b) { return trace_record(TraceOp::mul, a, b); }
friend Traced operator/(const Traced& a, const Traced& b) { return trace_record(TraceOp::div, a, b); }
friend Traced operator-(const Traced& a) { return trace_record(TraceOp::neg, a, a); }
friend Traced operator+(const Traced& a) { return a; }
friend Traced sqr(const Traced& a) { return trace_record(TraceOp::sqr, a, a); }
friend Traced sqrt(const Traced& a) { return trace_record(TraceOp::sqrt, a, a); }
friend Traced exp(const Traced& a) { return trace_record(TraceOp::exp, a, a); }
friend Traced log(const Traced& a) { return trace_record(TraceOp::log, a, a); }
friend Traced sin(const Traced& a) { return trace_record(TraceOp::sin, a, a); }
friend Traced cos(const Traced& a) { return trace_record(TraceOp::cos, a, a); }
friend Traced tan(const Traced& a) { return trace_record(TraceOp::tan, a, a); }
friend Traced atan(const Traced& a) { return trace_record(TraceOp::atan, a, a); }
friend Traced asin(const Traced& a) { return trace_record(TraceOp::asin, a, a); }
friend Traced acos(const Traced& a) { return trace_record(TraceOp::acos, a, a); }
friend Traced pow(const Traced& a, int n) { return trace_record(TraceOp::pow_int, a, a, n); }
friend Traced pow(const Traced& a, double r) { return trace_record(TraceOp::pow, a, Traced(r)); }
friend Traced pow(const Traced& a, const Traced& b) { return trace_record(TraceOp::pow, a, b); }
friend bool certainly_positive(const Traced& a,
                               std::source_location where = std::source_location::current()) {
    return trace_decide(TraceOp::guard_positive, a, std::string("certainly_positive in ") +
                        where.function_name() + " (" + where.file_name() + ":" +
                        std::to_string(where.line()) + ")");
}
#line 298 "lit/trace.nw"
private:
    friend class TraceRecorder;
    Traced(int id, double v) : id_(id), v_(v) {}
    int id_ = -1;
    double v_ = 0.0;
};
#line 75 "lit/trace.nw"
}  // namespace verimob

namespace Eigen {
// <<Teach Eigen the recording scalar>>
#line 769 "lit/trace.nw"
template <> struct NumTraits<verimob::Traced> : verimob::NumTraitsBase<verimob::Traced, 2, 1, 1> {};
#line 79 "lit/trace.nw"
}  // namespace Eigen

namespace verimob {
// <<Represent a node of the trace as a polynomial in its atoms>>
#line 1020 "lit/trace.nw"
struct TraceMonomial {
    std::array<int, 4> atom{-1, -1, -1, -1};                // sorted node indices; -1 are unused places
    int degree = 0;
    auto operator<=>(const TraceMonomial&) const = default;
};
struct TraceTerm {
    TraceMonomial m;
    Interval c;
};
using TracePolynomial = std::vector<TraceTerm>;             // sorted by monomial, no zero coefficient
constexpr int trace_polynomial_terms = 24, trace_polynomial_degree = 4;
inline bool single_use(const TracePolynomial& p) {          // no atom in two terms
    std::vector<int> seen;
    for (const TraceTerm& t : p)
        for (int j = 0; j < t.m.degree; ++j) {
            const int a = t.m.atom[static_cast<std::size_t>(j)];
            if (j > 0 && a == t.m.atom[static_cast<std::size_t>(j - 1)]) continue;   // a square: one use
            if (std::find(seen.begin(), seen.end(), a) != seen.end()) return false;
            seen.push_back(a);
        }
    return true;
}
inline bool trace_exactly(const Interval& c, double v) { return c.lower() == v && c.upper() == v; }
inline void add_term(TracePolynomial& p, const TraceMonomial& m, const Interval& c) {
    const auto at = std::lower_bound(p.begin(), p.end(), m, [](const TraceTerm& t, const TraceMonomial& k) { return t.m < k; });
    if (at != p.end() && at->m == m) {
        at->c = at->c + c;
        if (trace_exactly(at->c, 0.0)) p.erase(at);
    } else if (!trace_exactly(c, 0.0)) {
        p.insert(at, {m, c});
    }
}
// <<Represent a node of the trace as a polynomial in its atoms>>
#line 1059 "lit/trace.nw"
inline std::optional<TraceMonomial> times(const TraceMonomial& a, const TraceMonomial& b) {
    if (a.degree + b.degree > trace_polynomial_degree) return std::nullopt;
    TraceMonomial m;
    std::merge(a.atom.begin(), a.atom.begin() + a.degree, b.atom.begin(), b.atom.begin() + b.degree, m.atom.begin());
    m.degree = a.degree + b.degree;
    return m;
}
inline std::optional<TracePolynomial> times(const TracePolynomial& a, const TracePolynomial& b) {
    TracePolynomial p;
    for (const TraceTerm& x : a)
        for (const TraceTerm& y : b) {
            const std::optional<TraceMonomial> m = times(x.m, y.m);
            if (!m) return std::nullopt;
            add_term(p, *m, x.c * y.c);
            if (static_cast<int>(p.size()) > trace_polynomial_terms) return std::nullopt;
        }
    return p;
}
// <<Define the trace>>
#line 349 "lit/trace.nw"
struct TraceStatistics {
    long operations = 0;      // operations the model executed while recording (inputs and literals too)
    int recorded = 0;         // nodes on the tape before dead ones were dropped
    int nodes = 0;            // nodes of the finished trace
    int guards = 0, constants = 0, sin_cos_pairs = 0;
    int identities = 0;       // nodes that enclosure replays evaluate reduced by sin^2 + cos^2 = 1
    int enclosure_nodes = 0;  // nodes of the enclosure program (0: enclosure replays use the point program)
};
class Trace {
public:
    int dim() const noexcept { return dim_; }
    int size() const noexcept { return static_cast<int>(nodes_.size()); }
    const TraceStatistics& statistics() const noexcept { return stats_; }
    const std::vector<TraceNode>& nodes() const noexcept { return nodes_; }
    const std::vector<TraceNode>& enclosure_nodes() const noexcept { return enc_nodes_.empty() ? nodes_ : enc_nodes_; }
    const std::vector<std::string>& state_names() const noexcept { return names_; }
    void set_state_names(std::vector<std::string> names) { names_ = std::move(names); }
    template <class U> VectorX<U> operator()(const VectorX<U>& x, const U& t) const;
    void derive_enclosure_program();          // sin^2 + cos^2 = 1 for the enclosure replays
private:
    int emit_polynomial(const TracePolynomial& p, const std::vector<int>& renamed,
                        std::vector<TraceNode>& E, std::map<std::tuple<int, int, int, int>, int>& emitted);
    friend class TraceRecorder;
    template <class U> U constant_as(int k) const;
    template <class U> void check_guard(const TraceNode& n, bool answer, const U& v) const;
    template <class U>
    std::size_t solve_block(const std::vector<TraceBlock>& blocks, int k, std::vector<U>& v, std::size_t at) const;
    int dim_ = 0;
    std::vector<TraceNode> nodes_;
    std::vector<TraceConstant> consts_;
    std::vector<TraceGuard> guards_;
    std::vector<TraceBlock> blocks_;
    std::vector<int> outputs_;
    std::vector<TraceNode> enc_nodes_;        // the enclosure program: empty, or the nodes reduced
    std::vector<TraceBlock> enc_blocks_;
    std::vector<int> enc_outputs_;
    std::vector<std::string> names_;
    TraceStatistics stats_;
};
// <<Define the recorder>>
#line 398 "lit/trace.nw"
inline thread_local TraceRecorder* active_trace_recorder = nullptr;
class TraceRecorder {
public:
    explicit TraceRecorder(bool simplify = true) : simplify_(simplify), previous_(active_trace_recorder) {
        active_trace_recorder = this;
    }
    ~TraceRecorder() { active_trace_recorder = previous_; }
    TraceRecorder(const TraceRecorder&) = delete;
    TraceRecorder& operator=(const TraceRecorder&) = delete;
    static TraceRecorder& active() {
        if (!active_trace_recorder)
            throw TraceError("verimob::Traced: an operation on a traced value outside a recording "
                             "(make and evaluate the model inside record_trace)");
        return *active_trace_recorder;
    }
    Traced input(int k, double v) { ++operations_; return Traced(append({TraceOp::input, -1, -1, k}, v), v); }
    Traced constant(const Interval& enclosure, double value);
    Traced apply(TraceOp op, const Traced& a, const Traced& b, int k);
    bool decide(TraceOp test, const Traced& a, std::string where);
    bool is_exact(const Traced& a, double c) const;
    VectorX<Traced> solve(const MatrixX<Traced>& M, const VectorX<Traced>& b, const std::string& who,
                          const std::string& what);
    Trace finish(const VectorX<Traced>& y, int dim);
private:
    
// <<Declare the tables of the recorder>>
#line 451 "lit/trace.nw"
struct Key {
    std::uint64_t a, b;
    bool operator==(const Key&) const = default;
};
struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
        return std::hash<std::uint64_t>()(k.a * 0x9e3779b97f4a7c15ULL ^ (k.b + 0x632be59bd9b4e019ULL));
    }
};
static Key key_of(const TraceNode& n) {
    return {static_cast<std::uint64_t>(n.op) << 56 ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(n.k)),
            static_cast<std::uint64_t>(static_cast<std::uint32_t>(n.a)) << 32 ^
                static_cast<std::uint32_t>(n.b)};
}
std::unordered_map<Key, int, KeyHash> shared_;
std::unordered_map<Key, int, KeyHash> constant_of_;       // (lower, upper) bits -> constants with them
#line 423 "lit/trace.nw"
    int intern(const Traced& a) { return a.id_ >= 0 ? a.id_ : constant(Interval(a.v_), a.v_).id_; }
    int append(TraceNode n, double v) {
        nodes_.push_back(n);
        values_.push_back(v);
        return static_cast<int>(nodes_.size()) - 1;
    }
    int append_shared(TraceNode n, double v);
    bool simplify_;
    TraceRecorder* previous_;
    long operations_ = 0;
    std::vector<TraceNode> nodes_;
    std::vector<double> values_;
    std::vector<TraceConstant> consts_;
    std::vector<TraceGuard> guards_;
    std::vector<TraceBlock> blocks_;
};
inline Traced trace_record(TraceOp op, const Traced& a, const Traced& b, int k) {
    return TraceRecorder::active().apply(op, a, b, k);
}
inline bool trace_decide(TraceOp test, const Traced& a, std::string where) {
    return TraceRecorder::active().decide(test, a, std::move(where));
}
// <<Define the recorder>>
#line 470 "lit/trace.nw"
inline int TraceRecorder::append_shared(TraceNode n, double v) {
    if (!simplify_) return append(n, v);
    const auto [it, fresh] = shared_.try_emplace(key_of(n), 0);
    if (fresh) it->second = append(n, v);
    return it->second;
}
inline Traced TraceRecorder::constant(const Interval& enclosure, double value) {
    ++operations_;
    const int k = static_cast<int>(consts_.size());
    if (simplify_) {
        const Key key{std::bit_cast<std::uint64_t>(enclosure.lower()) ^ std::bit_cast<std::uint64_t>(value),
                      std::bit_cast<std::uint64_t>(enclosure.upper())};
        const auto it = constant_of_.find(key);
        if (it != constant_of_.end()) {
            const TraceConstant& c = consts_[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(it->second)].k)];
            if (std::bit_cast<std::uint64_t>(c.value) == std::bit_cast<std::uint64_t>(value) &&
                c.enclosure.lower() == enclosure.lower() && c.enclosure.upper() == enclosure.upper())
                return Traced(it->second, value);       // else a hash collision: a separate constant
        }
        consts_.push_back({enclosure, value});
        const int id = append({TraceOp::constant, -1, -1, k}, value);
        constant_of_.try_emplace(key, id);
        return Traced(id, value);
    }
    consts_.push_back({enclosure, value});
    return Traced(append({TraceOp::constant, -1, -1, k}, value), value);
}
inline bool TraceRecorder::is_exact(const Traced& a, double c) const {
    if (a.id_ < 0) return a.v_ == c;
    const TraceNode& n = nodes_[static_cast<std::size_t>(a.id_)];
    if (n.op != TraceOp::constant) return false;
    const TraceConstant& k = consts_[static_cast<std::size_t>(n.k)];
    return k.value == c && k.enclosure.lower() == c && k.enclosure.upper() == c;
}
// <<Define the recorder>>
#line 518 "lit/trace.nw"
inline Traced TraceRecorder::apply(TraceOp op, const Traced& a, const Traced& b, int k) {
    ++operations_;
    const bool binary = is_binary(op);
    const double v = trace_apply<double>(op, a.v_, b.v_, k);
    int ia = intern(a), ib = binary ? intern(b) : -1;
    if (simplify_) {
        
// <<Fold an operation on constants>>
#line 533 "lit/trace.nw"
const auto constant_index = [&](int id) {
    const TraceNode& n = nodes_[static_cast<std::size_t>(id)];
    return n.op == TraceOp::constant ? n.k : -1;
};
const int ca = constant_index(ia), cb = binary ? constant_index(ib) : ca;
if (ca >= 0 && cb >= 0) {
    const Interval& xa = consts_[static_cast<std::size_t>(ca)].enclosure;
    const Interval& xb = consts_[static_cast<std::size_t>(cb)].enclosure;
    return constant(trace_apply<Interval>(op, xa, xb, k), v);
}
#line 525 "lit/trace.nw"
        
// <<Drop an operation with an exact neutral or absorbing constant>>
#line 546 "lit/trace.nw"
const Traced A(ia, a.v_), B(ib, b.v_);
const auto negated = [&](int id) {                    // the operand of a negation, or -1
    const TraceNode& n = nodes_[static_cast<std::size_t>(id)];
    return n.op == TraceOp::neg ? n.a : -1;
};
switch (op) {
case TraceOp::add:
    if (is_exact(B, 0.0)) return A;
    if (is_exact(A, 0.0)) return B;
    if (const int nb = negated(ib); nb >= 0) return apply(TraceOp::sub, A, Traced(nb, -b.v_), 0);
    if (const int na = negated(ia); na >= 0) return apply(TraceOp::sub, B, Traced(na, -a.v_), 0);
    break;
case TraceOp::sub:
    if (is_exact(B, 0.0)) return A;
    if (is_exact(A, 0.0)) return apply(TraceOp::neg, B, B, 0);
    if (const int nb = negated(ib); nb >= 0) return apply(TraceOp::add, A, Traced(nb, -b.v_), 0);
    break;
case TraceOp::mul:
    if (is_exact(B, 1.0)) return A;
    if (is_exact(A, 1.0)) return B;
    if (is_exact(A, 0.0)) return A;                   // finite states: 0 y = 0 (up to its sign)
    if (is_exact(B, 0.0)) return B;
    if (is_exact(B, -1.0)) return apply(TraceOp::neg, A, A, 0);
    if (is_exact(A, -1.0)) return apply(TraceOp::neg, B, B, 0);
    if (negated(ia) >= 0 && negated(ib) >= 0)
        return apply(TraceOp::mul, Traced(negated(ia), -a.v_), Traced(negated(ib), -b.v_), 0);
    break;
case TraceOp::div:
    if (is_exact(B, 1.0)) return A;
    break;
case TraceOp::neg:
    if (nodes_[static_cast<std::size_t>(ia)].op == TraceOp::neg)
        return Traced(nodes_[static_cast<std::size_t>(ia)].a, v);
    break;
case TraceOp::pow_int:
    if (k == 1) return A;
    break;
default: break;
}
#line 526 "lit/trace.nw"
        if ((op == TraceOp::add || op == TraceOp::mul) && ib < ia) std::swap(ia, ib);
    }
    return Traced(append_shared({op, ia, ib, k}, v), v);
}
// <<Define the recorder>>
#line 594 "lit/trace.nw"
inline bool TraceRecorder::decide(TraceOp test, const Traced& a, std::string where) {
    const auto answer = [&](const auto& v) {
        return test == TraceOp::guard_positive ? certainly_positive(v) : is_finite_value(v);
    };
    const bool b = answer(a.v_);
    const int ia = intern(a);
    const TraceNode& n = nodes_[static_cast<std::size_t>(ia)];
    if (n.op == TraceOp::constant && answer(consts_[static_cast<std::size_t>(n.k)].enclosure) == b) return b;
    guards_.push_back({test, b, std::move(where)});
    append({test, ia, -1, static_cast<int>(guards_.size()) - 1}, 0.0);
    return b;
}
// <<Define the recorder>>
#line 622 "lit/trace.nw"
inline VectorX<Traced> TraceRecorder::solve(const MatrixX<Traced>& M, const VectorX<Traced>& b,
                                            const std::string& who, const std::string& what) {
    const int n = static_cast<int>(M.rows());
    TraceBlock block{n, {}, who, what};
    Eigen::MatrixXd Md(n, n);
    Eigen::VectorXd bd(n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) { block.operands.push_back(intern(M(i, j))); Md(i, j) = M(i, j).v_; }
    for (int i = 0; i < n; ++i) { block.operands.push_back(intern(b(i))); bd(i) = b(i).v_; }
    const Eigen::VectorXd xd = solve_symmetric(Md, bd, who, what);
    operations_ += n;
    blocks_.push_back(std::move(block));
    const int k = static_cast<int>(blocks_.size()) - 1;
    VectorX<Traced> x(n);
    const int head = append({TraceOp::solve, -1, -1, k}, xd(0));
    x(0) = Traced(head, xd(0));
    for (int i = 1; i < n; ++i) x(i) = Traced(append({TraceOp::solve_part, head, -1, k}, xd(i)), xd(i));
    return x;
}
inline VectorX<Traced> solve_symmetric(const MatrixX<Traced>& M, const VectorX<Traced>& b, const std::string& who,
                                       const std::string& what = "matrix") {
    return TraceRecorder::active().solve(M, b, who, what);
}
// <<Define the recorder>>
#line 653 "lit/trace.nw"
inline Trace TraceRecorder::finish(const VectorX<Traced>& y, int dim) {
    std::vector<int> out;
    for (Eigen::Index i = 0; i < y.size(); ++i) out.push_back(intern(y(i)));
    const std::size_t N = nodes_.size();
    std::vector<char> live(N, simplify_ ? 0 : 1);
    
// <<Mark the nodes that the outputs and the guards need>>
#line 674 "lit/trace.nw"
for (int o : out) live[static_cast<std::size_t>(o)] = 1;
for (std::size_t i = 0; i < N; ++i)
    if (nodes_[i].op == TraceOp::guard_positive || nodes_[i].op == TraceOp::guard_finite) live[i] = 1;
for (std::size_t i = N; i-- > 0;) {
    if (!live[i]) continue;
    if (nodes_[i].a >= 0) live[static_cast<std::size_t>(nodes_[i].a)] = 1;     // a part: its solve
    if (nodes_[i].b >= 0) live[static_cast<std::size_t>(nodes_[i].b)] = 1;
    if (nodes_[i].op == TraceOp::solve)
        for (int o : blocks_[static_cast<std::size_t>(nodes_[i].k)].operands) live[static_cast<std::size_t>(o)] = 1;
}
for (std::size_t i = 0; i < N; ++i)                          // a live solve keeps all its result slots
    if (nodes_[i].op == TraceOp::solve_part && live[static_cast<std::size_t>(nodes_[i].a)]) live[i] = 1;
std::unordered_map<int, int> sine_of, cosine_of;          // operand -> live sin / cos node
for (std::size_t i = 0; i < N && simplify_; ++i) {
    if (live[i] && nodes_[i].op == TraceOp::sin) sine_of[nodes_[i].a] = static_cast<int>(i);
    if (live[i] && nodes_[i].op == TraceOp::cos) cosine_of[nodes_[i].a] = static_cast<int>(i);
}
#line 659 "lit/trace.nw"
    Trace tr;
    tr.dim_ = dim;
    tr.guards_ = guards_;
    tr.stats_.operations = operations_;
    tr.stats_.recorded = static_cast<int>(N);
    
// <<Renumber the live nodes, pairing sine and cosine>>
#line 698 "lit/trace.nw"
std::vector<int> renamed(N, -1);
for (std::size_t i = 0; i < N; ++i) {
    if (!live[i] || renamed[i] >= 0) continue;
    TraceNode n = nodes_[i];
    if (n.a >= 0) n.a = renamed[static_cast<std::size_t>(n.a)];
    if (n.b >= 0) n.b = renamed[static_cast<std::size_t>(n.b)];
    if (n.op == TraceOp::constant) {
        tr.consts_.push_back(consts_[static_cast<std::size_t>(n.k)]);
        n.k = static_cast<int>(tr.consts_.size()) - 1;
    }
    if (n.op == TraceOp::solve) {
        TraceBlock block = blocks_[static_cast<std::size_t>(n.k)];
        for (int& o : block.operands) o = renamed[static_cast<std::size_t>(o)];
        tr.blocks_.push_back(std::move(block));
    }
    if (n.op == TraceOp::solve || n.op == TraceOp::solve_part) n.k = static_cast<int>(tr.blocks_.size()) - 1;
    const auto& partners = n.op == TraceOp::sin ? cosine_of : sine_of;
    const auto partner = n.op == TraceOp::sin || n.op == TraceOp::cos ? partners.find(nodes_[i].a) : partners.end();
    if (partner != partners.end()) {
        const int sine = tr.size();
        tr.nodes_.push_back({TraceOp::sin_cos, n.a, -1, 0});
        tr.nodes_.push_back({TraceOp::cos_of_pair, n.a, -1, 0});
        renamed[n.op == TraceOp::sin ? i : static_cast<std::size_t>(partner->second)] = sine;
        renamed[n.op == TraceOp::cos ? i : static_cast<std::size_t>(partner->second)] = sine + 1;
        ++tr.stats_.sin_cos_pairs;
        continue;
    }
    renamed[i] = tr.size();
    tr.nodes_.push_back(n);
}
#line 665 "lit/trace.nw"
    for (int o : out) tr.outputs_.push_back(renamed[static_cast<std::size_t>(o)]);
    tr.stats_.nodes = tr.size();
    tr.stats_.guards = static_cast<int>(tr.guards_.size());
    tr.stats_.constants = static_cast<int>(tr.consts_.size());
    return tr;
}
// <<Reduce a polynomial by the identity of a sine-cosine pair>>
#line 1084 "lit/trace.nw"
inline TracePolynomial reduce_by_pair(const TracePolynomial& p, int s) {
    TracePolynomial q;
    std::vector<TraceTerm> work(p.begin(), p.end());
    while (!work.empty()) {
        const TraceTerm t = work.back();
        work.pop_back();
        if (std::count(t.m.atom.begin(), t.m.atom.begin() + t.m.degree, s) < 2) { add_term(q, t.m, t.c); continue; }
        TraceMonomial rest;                                   // t.m without s^2
        std::copy_if(t.m.atom.begin(), t.m.atom.begin() + t.m.degree, rest.atom.begin(),
                     [&, skipped = 0](int a) mutable { return a != s || ++skipped > 2; });
        rest.degree = t.m.degree - 2;
        work.push_back({rest, t.c});
        const TraceMonomial cc{{s + 1, s + 1, -1, -1}, 2};
        work.push_back({*times(rest, cc), -t.c});
    }
    return q;
}
// <<Drop the dead nodes of the enclosure program>>
#line 1339 "lit/trace.nw"
inline void drop_dead_nodes(std::vector<TraceNode>& E, std::vector<TraceBlock>& blocks, std::vector<int>& outputs) {
    const std::size_t N = E.size();
    std::vector<char> live(N, 0);
    for (int o : outputs) live[static_cast<std::size_t>(o)] = 1;
    for (std::size_t i = N; i-- > 0;) {
        const TraceOp op = E[i].op;
        if (op == TraceOp::guard_positive || op == TraceOp::guard_finite) live[i] = 1;
        if (op == TraceOp::cos_of_pair && live[i]) live[i - 1] = 1;           // its sine computes it
        if (!live[i]) continue;
        if (E[i].a >= 0) live[static_cast<std::size_t>(E[i].a)] = 1;
        if (E[i].b >= 0) live[static_cast<std::size_t>(E[i].b)] = 1;
        if (op == TraceOp::solve || op == TraceOp::solve_for_intervals)
            for (int o : blocks[static_cast<std::size_t>(E[i].k)].operands) live[static_cast<std::size_t>(o)] = 1;
    }
    for (std::size_t i = 0; i < N; ++i) {                                  // pairs and solves stay whole
        if (E[i].op == TraceOp::cos_of_pair && live[i - 1]) live[i] = 1;
        if (E[i].op == TraceOp::solve_part && live[static_cast<std::size_t>(E[i].a)]) live[i] = 1;
    }
    std::vector<int> renamed(N, -1);
    std::vector<TraceNode> kept;
    for (std::size_t i = 0; i < N; ++i) {
        if (!live[i]) continue;
        TraceNode n = E[i];
        if (n.a >= 0) n.a = renamed[static_cast<std::size_t>(n.a)];
        if (n.b >= 0) n.b = renamed[static_cast<std::size_t>(n.b)];
        renamed[i] = static_cast<int>(kept.size());
        kept.push_back(n);
    }
    for (TraceBlock& b : blocks)
        for (int& o : b.operands) o = renamed[static_cast<std::size_t>(o)];
    for (int& o : outputs) o = renamed[static_cast<std::size_t>(o)];
    E = std::move(kept);
}
// <<Derive the enclosure program of a trace>>
#line 1108 "lit/trace.nw"
inline void Trace::derive_enclosure_program() {
    const std::size_t N = nodes_.size();
    std::vector<std::optional<TracePolynomial>> poly(N);
    std::vector<int> pairs;                                   // the sines of the sin-cos pairs
    const auto operand = [&](int a) {
        if (poly[static_cast<std::size_t>(a)]) return *poly[static_cast<std::size_t>(a)];
        TraceMonomial m;
        m.atom[0] = a;
        m.degree = 1;
        return TracePolynomial{{m, Interval(1.0)}};
    };
    std::vector<char> rewrite(N, 0);
    for (std::size_t i = 0; i < N; ++i) {
        const TraceNode& n = nodes_[i];
        
// <<Write one node as a polynomial, or leave it an atom>>
#line 1161 "lit/trace.nw"
switch (n.op) {
case TraceOp::constant: poly[i] = TracePolynomial{{TraceMonomial{}, consts_[static_cast<std::size_t>(n.k)].enclosure}}; break;
case TraceOp::add: case TraceOp::sub: {
    TracePolynomial p = operand(n.a);
    for (const TraceTerm& t : operand(n.b)) add_term(p, t.m, n.op == TraceOp::add ? t.c : -t.c);
    if (static_cast<int>(p.size()) <= trace_polynomial_terms) poly[i] = std::move(p);
    break;
}
case TraceOp::neg: {
    TracePolynomial p = operand(n.a);
    for (TraceTerm& t : p) t.c = -t.c;
    poly[i] = std::move(p);
    break;
}
case TraceOp::mul: poly[i] = times(operand(n.a), operand(n.b)); break;
case TraceOp::sqr: poly[i] = times(operand(n.a), operand(n.a)); break;
case TraceOp::div: {
    const TraceNode& d = nodes_[static_cast<std::size_t>(n.b)];
    if (d.op != TraceOp::constant) break;
    const Interval& den = consts_[static_cast<std::size_t>(d.k)].enclosure;
    if (!certainly_positive(den) && !certainly_positive(-den)) break;      // 0 in the divisor: an atom
    const Interval r = Interval(1.0) / den;
    TracePolynomial p = operand(n.a);
    for (TraceTerm& t : p) t.c = t.c * r;
    poly[i] = std::move(p);
    break;
}
default: break;                                               // an atom
}
#line 1123 "lit/trace.nw"
        if (n.op == TraceOp::sin_cos) pairs.push_back(static_cast<int>(i));
        if (!poly[i] || pairs.empty()) continue;
        TracePolynomial reduced = *poly[i];
        for (int sine : pairs) reduced = reduce_by_pair(reduced, sine);
        const auto terms = [&](int a) { return a >= 0 && poly[static_cast<std::size_t>(a)] ? poly[static_cast<std::size_t>(a)]->size() : std::size_t{1}; };
        const bool cancelled = (n.op == TraceOp::add || n.op == TraceOp::sub) && poly[i]->size() < terms(n.a) + terms(n.b);
        if ((reduced.size() < poly[i]->size() || cancelled) && single_use(reduced)) {
            rewrite[i] = 1;
            poly[i] = std::move(reduced);
        }
    }
    const bool cramer = std::any_of(blocks_.begin(), blocks_.end(), [](const TraceBlock& b) { return b.n == 2; });
    if (!cramer && std::find(rewrite.begin(), rewrite.end(), 1) == rewrite.end()) return;   // nothing to gain
    
// <<Copy the point program, emitting the rewritten nodes as polynomials>>
#line 1200 "lit/trace.nw"
std::vector<TraceNode> E;
std::vector<TraceBlock> blocks;
std::vector<int> renamed(N, -1);
std::map<std::tuple<int, int, int, int>, int> emitted;       // (op, a, b, k) -> node of E
for (std::size_t i = 0; i < N; ++i) {
    if (rewrite[i]) { renamed[i] = emit_polynomial(*poly[i], renamed, E, emitted); continue; }
    if (nodes_[i].op == TraceOp::solve && blocks_[static_cast<std::size_t>(nodes_[i].k)].n == 2) {
        
// <<Solve a system of two by Cramer's rule in the enclosure program>>
#line 1267 "lit/trace.nw"
const TraceBlock& block = blocks_[static_cast<std::size_t>(nodes_[i].k)];
const auto op = [&](int j) { return block.operands[static_cast<std::size_t>(j)]; };  // M by columns, then b
const auto node = [&](TraceOp o, int a, int b) {
    const auto [it, fresh] = emitted.try_emplace({static_cast<int>(o), a, b, 0}, 0);
    if (fresh) { it->second = static_cast<int>(E.size()); E.push_back({o, a, b, 0}); }
    return it->second;
};
const auto product = [&](int a, int b) { return a == b ? node(TraceOp::sqr, a, -1) : node(TraceOp::mul, std::min(a, b), std::max(a, b)); };
const auto r = [&](int j) { return renamed[static_cast<std::size_t>(op(j))]; };
TraceBlock copy = block;                                      // the elimination, for Interval replays
for (int& o : copy.operands) o = renamed[static_cast<std::size_t>(o)];
blocks.push_back(std::move(copy));
const int eliminated = static_cast<int>(E.size());
E.push_back({TraceOp::solve_for_intervals, -1, -1, static_cast<int>(blocks.size()) - 1});
E.push_back({TraceOp::solve_part, eliminated, -1, static_cast<int>(blocks.size()) - 1});
std::optional<TracePolynomial> d = times(operand(op(0)), operand(op(3)));
const std::optional<TracePolynomial> off = times(operand(op(2)), operand(op(1)));
if (d && off) {
    for (const TraceTerm& t : *off) add_term(*d, t.m, -t.c);
    for (int sine : pairs) *d = reduce_by_pair(*d, sine);
}
const int det = d && single_use(*d) ? emit_polynomial(*d, renamed, E, emitted)
                                    : node(TraceOp::sub, product(r(0), r(3)), product(r(2), r(1)));
for (const int minor : {r(0), det}) {
    guards_.push_back({TraceOp::guard_positive, true, block.who + ": the " + block.what + " of two unknowns, solved "
                       "by Cramer's rule, needs a certainly positive leading minor (pivot)"});
    E.push_back({TraceOp::guard_positive, minor, -1, static_cast<int>(guards_.size()) - 1});
}
const int x1 = node(TraceOp::div, node(TraceOp::sub, product(r(3), r(4)), product(r(2), r(5))), det);
const int x2 = node(TraceOp::div, node(TraceOp::sub, product(r(0), r(5)), product(r(1), r(4))), det);
renamed[i] = node(TraceOp::meet, eliminated, x1);
renamed[i + 1] = node(TraceOp::meet, eliminated + 1, x2);
#line 1208 "lit/trace.nw"
        ++i;                                                  // the part: renamed above
        continue;
    }
    TraceNode n = nodes_[i];
    if (n.a >= 0) n.a = renamed[static_cast<std::size_t>(n.a)];
    if (n.b >= 0) n.b = renamed[static_cast<std::size_t>(n.b)];
    if (n.op == TraceOp::solve) {
        TraceBlock block = blocks_[static_cast<std::size_t>(n.k)];
        for (int& o : block.operands) o = renamed[static_cast<std::size_t>(o)];
        blocks.push_back(std::move(block));
    }
    if (n.op == TraceOp::solve || n.op == TraceOp::solve_part) n.k = static_cast<int>(blocks.size()) - 1;
    renamed[i] = static_cast<int>(E.size());
    E.push_back(n);
}
std::vector<int> outputs;
for (int o : outputs_) outputs.push_back(renamed[static_cast<std::size_t>(o)]);
drop_dead_nodes(E, blocks, outputs);
enc_nodes_ = std::move(E);
enc_blocks_ = std::move(blocks);
enc_outputs_ = std::move(outputs);
stats_.identities = static_cast<int>(std::count(rewrite.begin(), rewrite.end(), 1));
stats_.enclosure_nodes = static_cast<int>(enc_nodes_.size());
#line 1137 "lit/trace.nw"
}
// <<Emit a polynomial into the enclosure program>>
#line 1306 "lit/trace.nw"
inline int Trace::emit_polynomial(const TracePolynomial& p, const std::vector<int>& renamed,
                                  std::vector<TraceNode>& E,
                                  std::map<std::tuple<int, int, int, int>, int>& emitted) {
    const auto node = [&](TraceOp op, int a, int b, int k) {
        const auto [it, fresh] = emitted.try_emplace({static_cast<int>(op), a, b, k}, 0);
        if (fresh) { it->second = static_cast<int>(E.size()); E.push_back({op, a, b, k}); }
        return it->second;
    };
    const auto constant = [&](const Interval& c) {
        consts_.push_back({c, mid(c)});
        return node(TraceOp::constant, -1, -1, static_cast<int>(consts_.size()) - 1);
    };
    int sum = -1;
    for (const TraceTerm& t : p) {
        int prod = -1;
        for (int j = 0; j < t.m.degree; ++j) {
            const int a = renamed[static_cast<std::size_t>(t.m.atom[static_cast<std::size_t>(j)])];
            const bool square = j + 1 < t.m.degree && t.m.atom[static_cast<std::size_t>(j + 1)] == t.m.atom[static_cast<std::size_t>(j)];
            const int f = square ? node(TraceOp::sqr, a, -1, 0) : a;
            if (square) ++j;
            prod = prod < 0 ? f : node(TraceOp::mul, std::min(prod, f), std::max(prod, f), 0);
        }
        const bool negative = prod >= 0 && trace_exactly(t.c, -1.0);     // a constant term keeps its sign
        if (prod < 0) prod = constant(t.c);
        else if (!trace_exactly(t.c, 1.0) && !negative) prod = node(TraceOp::mul, constant(t.c), prod, 0);
        if (sum < 0) sum = negative ? node(TraceOp::neg, prod, -1, 0) : prod;
        else sum = node(negative ? TraceOp::sub : TraceOp::add, sum, prod, 0);
    }
    return sum >= 0 ? sum : constant(Interval(0.0));
}
// <<Teach Verimob the recording scalar>>
#line 740 "lit/trace.nw"
template <> struct ScalarTraits<Traced> {
    using value_type = Traced;
    static constexpr bool is_enclosure = false;
    static double midpoint(const Traced&) {
        throw TraceError("verimob::Traced: the midpoint of a traced value is asked for; it would freeze the "
                         "trace point into the tape; the model cannot be traced, use it untraced");
    }
    static bool known_zero(const Traced& x) {
        return x.node() < 0 ? x.value() == 0.0 : TraceRecorder::active().is_exact(x, 0.0);
    }
    static bool is_finite(const Traced& x) {
        return trace_decide(TraceOp::guard_finite, x, "is_finite_value (the check that the state is finite)");
    }
    static Traced decimal(std::string_view text) {
        return TraceRecorder::active().constant(ScalarTraits<Interval>::decimal(text),
                                                ScalarTraits<double>::decimal(text));
    }
    static Traced pi() { return TraceRecorder::active().constant(pi_interval(), ScalarTraits<double>::pi()); }
    static Traced from_interval(const Interval& p) {
        return TraceRecorder::active().constant(p, ScalarTraits<double>::from_interval(p));
    }
};
inline std::ostream& operator<<(std::ostream& os, const Traced& x) {
    return os << "traced node #" << x.node() << " (" << x.value() << " at the trace point)";
}
static_assert(Scalar<Traced>);
// <<Replay the trace in an arithmetic>>
#line 779 "lit/trace.nw"
template <class U> U Trace::constant_as(int k) const {
    const TraceConstant& c = consts_[static_cast<std::size_t>(k)];
    if constexpr (is_enclosure_v<U>) return param_cast<U>(c.enclosure);
    else return U(c.value);
}
template <class U> void Trace::check_guard(const TraceNode& n, bool answer, const U& v) const {
    const TraceGuard& g = guards_[static_cast<std::size_t>(n.k)];
    if (answer != g.expected) [[unlikely]]
        throw TraceBranchError("verimob::Trace: the trace's branch at " + g.where +
                               " does not hold for this state: re-trace or use the untraced model (the answer "
                               "was " + (g.expected ? "true" : "false") + " at the trace point, here the value is " +
                               describe_value(v) + ")");
}
// <<Replay the trace in an arithmetic>>
#line 795 "lit/trace.nw"
template <class U>
std::size_t Trace::solve_block(const std::vector<TraceBlock>& blocks, int k, std::vector<U>& v, std::size_t at) const {
    const TraceBlock& block = blocks[static_cast<std::size_t>(k)];
    const int n = block.n;
    if constexpr (std::is_same_v<U, double>)
        if (n <= 8) {
            
// <<Solve a small system in double on the stack, as solve_spd does>>
#line 824 "lit/trace.nw"
const auto op = [&](int r, int c) { return v[static_cast<std::size_t>(block.operands[static_cast<std::size_t>(c * n + r)])]; };
std::array<double, 64> L{};
std::array<double, 8> D{}, x{};
for (int j = 0; j < n; ++j) {
    double d = op(j, j);
    for (int l = 0; l < j; ++l) d -= L[j * 8 + l] * L[j * 8 + l] * D[l];
    if (!certainly_positive(d))
        throw LinearSystemError(block.who + ": the " + block.what + " is not certainly positive definite: pivot D" +
                                std::to_string(j + 1) + " = " + describe_value(d));
    D[j] = d;
    for (int i = j + 1; i < n; ++i) {
        double s = op(i, j);
        for (int l = 0; l < j; ++l) s -= L[i * 8 + l] * L[j * 8 + l] * D[l];
        L[i * 8 + j] = s / d;
    }
}
for (int i = 0; i < n; ++i) {
    double y = v[static_cast<std::size_t>(block.operands[static_cast<std::size_t>(n * n + i)])];
    for (int l = 0; l < i; ++l) y -= L[i * 8 + l] * x[l];
    x[i] = y;
}
for (int i = 0; i < n; ++i) x[i] = x[i] / D[i];
for (int i = n - 1; i >= 0; --i)
    for (int l = i + 1; l < n; ++l) x[i] -= L[l * 8 + i] * x[l];
for (int i = 0; i < n; ++i) v[at + static_cast<std::size_t>(i)] = x[i];
#line 802 "lit/trace.nw"
            return static_cast<std::size_t>(n - 1);
        }
    MatrixX<U> M(n, n);
    VectorX<U> b(n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) M(i, j) = v[static_cast<std::size_t>(block.operands[static_cast<std::size_t>(j * n + i)])];
    for (int i = 0; i < n; ++i) b(i) = v[static_cast<std::size_t>(block.operands[static_cast<std::size_t>(n * n + i)])];
    const VectorX<U> x = solve_symmetric(M, b, block.who, block.what);
    for (int i = 0; i < n; ++i) v[at + static_cast<std::size_t>(i)] = x(i);
    return static_cast<std::size_t>(n - 1);                  // the result slots that follow the solve
}
// <<Replay the trace in an arithmetic>>
#line 852 "lit/trace.nw"
template <class U> VectorX<U> Trace::operator()(const VectorX<U>& x, const U& t) const {
    if (x.size() != dim_)
        throw TraceError("verimob::Trace: the state has " + std::to_string(x.size()) + " entries, the trace " +
                         std::to_string(dim_));
    const bool reduced = is_enclosure_v<U> && !enc_nodes_.empty();
    const std::vector<TraceNode>& nodes = reduced ? enc_nodes_ : nodes_;
    const std::vector<TraceBlock>& blocks = reduced ? enc_blocks_ : blocks_;
    const std::vector<int>& outputs = reduced ? enc_outputs_ : outputs_;
    
// <<Take the array of values of the replay>>
#line 903 "lit/trace.nw"
std::vector<U> own;
std::vector<U>* values = &own;
if constexpr (std::is_same_v<U, double>) {
    thread_local std::vector<double> reused;
    values = &reused;
}
values->resize(nodes.size());
std::vector<U>& v = *values;
#line 861 "lit/trace.nw"
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const TraceNode& n = nodes[i];
        switch (n.op) {
        case TraceOp::add: v[i] = v[n.a] + v[n.b]; break;
        case TraceOp::sub: v[i] = v[n.a] - v[n.b]; break;
        case TraceOp::mul: v[i] = v[n.a] * v[n.b]; break;
        case TraceOp::div: v[i] = v[n.a] / v[n.b]; break;
        case TraceOp::neg: v[i] = -v[n.a]; break;
        case TraceOp::input: v[i] = n.k < dim_ ? x(n.k) : t; break;
        case TraceOp::constant: v[i] = constant_as<U>(n.k); break;
        case TraceOp::guard_positive: check_guard(n, certainly_positive(v[n.a]), v[n.a]); break;
        case TraceOp::guard_finite: check_guard(n, is_finite_value(v[n.a]), v[n.a]); break;
        case TraceOp::sin_cos:
            if constexpr (std::is_same_v<U, double>) ::sincos(v[n.a], &v[i], &v[i + 1]);
            else { v[i] = sin(v[n.a]); v[i + 1] = cos(v[n.a]); }
            ++i;
            break;
        case TraceOp::solve: i += solve_block(blocks, n.k, v, i); break;
        case TraceOp::solve_for_intervals:                        // only Interval meets two solutions
            if constexpr (std::is_same_v<U, Interval>) i += solve_block(blocks, n.k, v, i);
            else i += static_cast<std::size_t>(blocks[static_cast<std::size_t>(n.k)].n - 1);
            break;
        case TraceOp::meet:
            if constexpr (std::is_same_v<U, Interval>) v[i] = meet_enclosures(v[n.a], v[n.b]);
            else v[i] = v[n.b];
            break;
        default: v[i] = trace_apply<U>(n.op, v[n.a], v[n.b >= 0 ? n.b : n.a], n.k);
        }
    }
    VectorX<U> y(static_cast<Eigen::Index>(outputs.size()));
    for (std::size_t i = 0; i < outputs.size(); ++i) y(static_cast<Eigen::Index>(i)) = v[outputs[i]];
    return y;
}
// <<Record a trace of a right-hand side>>
#line 923 "lit/trace.nw"
struct TraceOptions {
    bool simplify = true;     // fold, share, drop identities and dead nodes, pair sin and cos
    bool pythagoras = true;   // and give enclosure replays a program reduced by sin^2 + cos^2 = 1
};
template <class Fn>
Trace record_trace(const Fn& f, const Eigen::VectorXd& x0, double t0 = 0.0, TraceOptions options = {}) {
    TraceRecorder recorder(options.simplify);
    const int n = static_cast<int>(x0.size());
    VectorX<Traced> x(n);
    for (int i = 0; i < n; ++i) x(i) = recorder.input(i, x0(i));
    const Traced t = recorder.input(n, t0);
    const VectorX<Traced> y = f(x, t);
    if (y.size() != n)
        throw TraceError("verimob::record_trace: f returned " + std::to_string(y.size()) +
                         " components for a state of dimension " + std::to_string(n));
    Trace tr = recorder.finish(y, n);
    if (options.simplify && options.pythagoras) tr.derive_enclosure_program();
    return tr;
}
template <template <class> class Model, class Params>
Trace trace_model(const Params& params, const Eigen::VectorXd& x0, double t0 = 0.0, TraceOptions options = {}) {
    Trace tr = record_trace([&](const VectorX<Traced>& x, const Traced& t) {
        const Model<Traced> model(params);
        return model.system.rhs(x, t);
    }, x0, t0, options);
    std::vector<std::string> names;
    const Model<double> plain(params);
    for (const auto& v : plain.system.variables()) names.push_back(v.name());
    for (const auto& v : plain.system.variables()) names.push_back(v.name() + "d");
    tr.set_state_names(std::move(names));
    return tr;
}
// <<Say which arithmetics replay a family's trace>>
#line 1400 "lit/trace.nw"
enum class Evaluation { traced, untraced };
template <template <class> class Model> inline constexpr bool traceable_model = true;
template <class U> constexpr bool replays_trace() {
    if constexpr (std::is_same_v<U, double>) return true;
    else if constexpr (std::is_same_v<U, Traced>) return false;
    else if constexpr (!requires { typename ScalarTraits<U>::value_type; }) return false;
    else {
        using V = typename ScalarTraits<U>::value_type;
        if constexpr (std::is_same_v<V, U>) return false;                       // another base arithmetic
        else if constexpr (std::is_same_v<V, double>) return is_enclosure_v<U>;  // Interval, Taylor models
        else return replays_trace<V>();                                           // F<S>, T<S> over those
    }
}
// <<Keep the trace of a model family>>
#line 1433 "lit/trace.nw"
class FamilyTrace {
public:
    static constexpr long max_recordings = 16;
    explicit FamilyTrace(bool wanted) : wanted_(wanted) {
        if (!wanted) reason_ = "the family evaluates the elements (made untraced, or its model is not traceable)";
    }
    template <template <class> class Model, class Params, class U>
    std::optional<VectorX<U>> evaluate(const Params& params, const VectorX<U>& x, const U& t);
    const Trace* current() const noexcept { return current_.load(std::memory_order_acquire); }
    long recordings() const noexcept { return recordings_.load(std::memory_order_relaxed); }
    long fallbacks() const noexcept { return fallbacks_.load(std::memory_order_relaxed); }
    std::string status() const;
private:
    template <template <class> class Model, class Params, class U>
    void record(const Params& params, const VectorX<U>& x, const U& t, const Trace* failed);
    const bool wanted_;
    std::atomic<const Trace*> current_{nullptr};   // the trace replayed now; one of recorded_
    std::vector<std::unique_ptr<const Trace>> recorded_;   // every trace made, kept while the family lives
    std::atomic<bool> refused_{false};
    std::atomic<long> recordings_{0}, fallbacks_{0};
    mutable std::mutex mutex_;                 // guards recording and reason_
    std::string reason_;                       // why the elements evaluated, last time they did
};
// <<Replay the family's trace, or say that the elements must evaluate>>
#line 1464 "lit/trace.nw"
template <template <class> class Model, class Params, class U>
std::optional<VectorX<U>> FamilyTrace::evaluate(const Params& params, const VectorX<U>& x, const U& t) {
    if constexpr (!replays_trace<U>() || !traceable_model<Model>) return std::nullopt;
    else {
        if (!wanted_ || refused_.load(std::memory_order_relaxed)) return std::nullopt;
        const Trace* tr = current_.load(std::memory_order_acquire);
        if (!tr) {
            record<Model>(params, x, t, nullptr);
            if (!(tr = current_.load(std::memory_order_acquire))) return std::nullopt;
        }
        if (x.size() != tr->dim()) return std::nullopt;
        try {
            return (*tr)(x, t);
        } catch (const TraceBranchError& e) {
            fallbacks_.fetch_add(1, std::memory_order_relaxed);
            if (recordings() < max_recordings) record<Model>(params, x, t, tr);
            const std::lock_guard<std::mutex> lock(mutex_);
            reason_ = e.what();
            return std::nullopt;
        }
    }
}
// <<Record the family's trace at the state of an evaluation>>
#line 1499 "lit/trace.nw"
template <template <class> class Model, class Params, class U>
void FamilyTrace::record(const Params& params, const VectorX<U>& x, const U& t, const Trace* failed) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (current_.load(std::memory_order_acquire) != failed || recordings() >= max_recordings) return;
    Eigen::VectorXd x0(x.size());
    double t0 = 0.0;
    try {
        for (Eigen::Index i = 0; i < x.size(); ++i) x0(i) = midpoint_value(x(i));
        t0 = midpoint_value(t);
    } catch (const std::exception&) {
        return;                                           // no midpoint yet (a Taylor input not set)
    }
    if (!x0.allFinite() || !std::isfinite(t0)) return;
    try {
        recorded_.push_back(std::make_unique<const Trace>(trace_model<Model>(params, x0, t0)));
        current_.store(recorded_.back().get(), std::memory_order_release);
        recordings_.fetch_add(1, std::memory_order_relaxed);
    } catch (const TraceError& e) {
        refused_.store(true, std::memory_order_relaxed);
        reason_ = std::string("the model cannot be traced: ") + e.what();
    } catch (const std::exception& e) {
        reason_ = std::string("the trace could not be recorded at this state: ") + e.what();
    }
}
inline std::string FamilyTrace::status() const {
    const Trace* tr = current();
    std::string s = tr ? "replays a trace of " + std::to_string(tr->size()) + " nodes" : "has no trace";
    s += " (" + std::to_string(recordings()) + " recordings, " + std::to_string(fallbacks()) +
         " evaluations left the recorded branches)";
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!reason_.empty()) s += "; the elements evaluated last because: " + reason_;
    return s;
}
#line 96 "lit/trace.nw"
}  // namespace verimob
