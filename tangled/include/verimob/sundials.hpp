// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 37 "lit/sundials.nw"
// verimob/sundials.hpp — floating-point integration of x' = f(x, t; p) with CVODES:
// Adams and BDF, Jacobians and forward sensitivities by AD, dense output.
#pragma once
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>
#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include "verimob/ad.hpp"
#include "verimob/interval.hpp"
#include "verimob/linalg.hpp"
#include "verimob/sensitivity_request.hpp"

namespace verimob {
namespace cvode_detail {
// <<Print a double in the shortest decimal that reads back>>
#line 502 "lit/sundials.nw"
inline std::string number(double v) { return detail::decimal(v); }
#line 67 "lit/sundials.nw"
}  // namespace cvode_detail
// <<Declare the errors of floating-point integration>>
#line 506 "lit/sundials.nw"
class IntegrationSetupError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

class IntegrationError : public std::runtime_error {
public:
    IntegrationError(const std::string& what, double t_reached, int flag, std::string flag_name,
                     std::exception_ptr cause = nullptr)
        : std::runtime_error(what), t_(t_reached), flag_(flag), name_(std::move(flag_name)),
          cause_(std::move(cause)) {}
    double t_reached() const noexcept { return t_; }
    int flag() const noexcept { return flag_; }
    const std::string& flag_name() const noexcept { return name_; }
    std::exception_ptr cause() const noexcept { return cause_; }   // what the model threw, if it did
private:
    double t_;
    int flag_;
    std::string name_;
    std::exception_ptr cause_;
};
// <<Define the ODE system with named states and parameters>>
#line 253 "lit/sundials.nw"
struct NamedValue {
    std::string name;
    double value;
};

template <class Fn>
class OdeSystem {
public:
    OdeSystem(Fn f, std::vector<std::string> state_names, std::vector<NamedValue> parameters = {})
        : f_(std::move(f)), states_(std::move(state_names)), params_(std::move(parameters)) {
        
// <<Check the names of the states and parameters>>
#line 295 "lit/sundials.nw"
if (states_.empty()) throw IntegrationSetupError("verimob::OdeSystem: a system needs at least one state");
std::vector<std::string> all = states_;
for (const auto& p : params_) {
    all.push_back(p.name);
    if (!std::isfinite(p.value))
        throw IntegrationSetupError("verimob::OdeSystem: parameter " + p.name + " has a non-finite value");
}
for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].empty()) throw IntegrationSetupError("verimob::OdeSystem: empty state or parameter name");
    for (std::size_t j = 0; j < i; ++j)
        if (all[i] == all[j])
            throw IntegrationSetupError("verimob::OdeSystem: name " + all[i] + " used twice");
}
#line 264 "lit/sundials.nw"
    }
    int dim() const { return static_cast<int>(states_.size()); }
    int parameter_count() const { return static_cast<int>(params_.size()); }
    const std::vector<std::string>& state_names() const { return states_; }
    const std::vector<NamedValue>& parameters() const { return params_; }
    Eigen::VectorXd nominal_parameters() const {
        Eigen::VectorXd p(parameter_count());
        for (int k = 0; k < parameter_count(); ++k) p(k) = params_[k].value;
        return p;
    }
    int state_index(std::string_view name) const { return find_name(name, states_, "state"); }
    int parameter_index(std::string_view name) const {
        return find_name(name, parameter_names(), "parameter");
    }
    
// <<Change a nominal parameter of an ODE system>>
#line 331 "lit/sundials.nw"
OdeSystem with_parameter(std::string_view name, double value) const {
    OdeSystem copy = *this;
    copy.params_[parameter_index(name)].value = value;
    return copy;
}
#line 279 "lit/sundials.nw"
    template <class U>
    VectorX<U> operator()(const VectorX<U>& x, const U& t, const VectorX<U>& p) const {
        return VectorX<U>(f_(x, t, p));
    }
private:
    
// <<Look up a state or parameter by name>>
#line 311 "lit/sundials.nw"
std::vector<std::string> parameter_names() const {
    std::vector<std::string> names;
    for (const auto& p : params_) names.push_back(p.name);
    return names;
}
static int find_name(std::string_view name, const std::vector<std::string>& names,
    const char* what) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<int>(i);
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw IntegrationSetupError("verimob::OdeSystem: no " + std::string(what) + " named " +
                                std::string(name) + " (known: " + (known.empty() ? "none" : known) + ")");
}
#line 285 "lit/sundials.nw"
    Fn f_;
    std::vector<std::string> states_;
    std::vector<NamedValue> params_;
};
// <<Make an ODE system from a callable>>
#line 342 "lit/sundials.nw"
template <class Fn>
struct IgnoreParameters {
    Fn f;
    template <class U>
    VectorX<U> operator()(const VectorX<U>& x, const U& t, const VectorX<U>&) const {
        return VectorX<U>(f(x, t));
    }
};

template <class Fn>
auto ode_system(Fn f, std::vector<std::string> state_names, std::vector<NamedValue> parameters) {
    return OdeSystem<Fn>(std::move(f), std::move(state_names), std::move(parameters));
}
template <class Fn>
    requires std::invocable<const Fn&, const Eigen::VectorXd&, const double&>
auto ode_system(Fn f, std::vector<std::string> state_names) {
    return OdeSystem<IgnoreParameters<Fn>>(IgnoreParameters<Fn>{std::move(f)},
        std::move(state_names));
}
// <<Define the settings of CVODE>>
#line 372 "lit/sundials.nw"
enum class Method { Adams, BDF };
enum class JacobianSource { AD, DifferenceQuotient };
enum class Iteration { Newton, FixedPoint };

struct CvodeSettings {
    Method method = Method::Adams;
    double rtol = 1e-8;                        // relative tolerance
    double atol = 1e-8;                        // absolute tolerance, every component
    JacobianSource jacobian = JacobianSource::AD;
    Iteration iteration = Iteration::Newton;   // FixedPoint needs no Jacobian
    long max_steps = 200000;                   // internal steps over the whole integration
    int max_order = 0;                         // 0: CVODE's default (12 Adams, 5 BDF)
    double max_step = 0.0;                     // 0: unbounded
    double min_step = 0.0;
    int max_error_test_failures = 7;           // per step, CVODE's default
    bool dense = false;                        // keep the interpolant of every step
};
// <<Define the output request>>
#line 396 "lit/sundials.nw"
class Output {
public:
    static Output at(std::vector<double> times) {
        Output o;
        o.times_ = std::move(times);
        return o;
    }
    static Output every_step(double t_end) {
        Output o;
        o.every_step_ = true;
        o.t_end_ = t_end;
        return o;
    }
    bool is_every_step() const { return every_step_; }
    const std::vector<double>& times() const { return times_; }
    double t_end() const {
        if (every_step_) return t_end_;
        return times_.empty() ? std::numeric_limits<double>::quiet_NaN() : times_.back();
    }
private:
    Output() = default;
    std::vector<double> times_;
    bool every_step_ = false;
    double t_end_ = std::numeric_limits<double>::quiet_NaN();
};
// <<Make an equally spaced time grid>>
#line 433 "lit/sundials.nw"
inline std::vector<double> time_grid(double a, double b, int n) {
    using cvode_detail::number;
    auto refuse = [](const std::string& why) { throw IntegrationSetupError("verimob::time_grid: " + why); };
    if (n < 1) refuse("n = " + std::to_string(n) + " must be at least 1");
    if (!std::isfinite(a)) refuse("a = " + number(a) + " is not finite");
    if (!std::isfinite(b)) refuse("b = " + number(b) + " is not finite");
    if (!(b > a)) refuse("b = " + number(b) + " must lie after a = " + number(a));
    if (!std::isfinite(b - a)) refuse("the width b - a of [" + number(a) + ", " + number(b) + "] overflows");
    std::vector<double> t(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) t[static_cast<std::size_t>(i)] = (i == n) ? b : a + (b - a) * i / n;
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
            refuse("the times do not increase strictly: n = " + std::to_string(n) + " is too large for [" +
                   number(a) + ", " + number(b) + "]");
    return t;
}
// <<Define the dense output>>
#line 569 "lit/sundials.nw"
class DenseOutput {
public:
    struct Piece {
        double t_left, t_right;                  // the step [t_n - h_n, t_n]
        std::vector<Eigen::VectorXd> x;          // x[k] = x^(k)(t_right) / k!
        std::vector<Eigen::MatrixXd> s;          // the same for the sensitivities
    };
    bool empty() const { return pieces_.empty(); }
    std::size_t size() const { return pieces_.size(); }
    double t_begin() const { return pieces_.front().t_left; }
    double t_end() const { return pieces_.back().t_right; }
    void append(Piece p) { pieces_.push_back(std::move(p)); }
    Eigen::VectorXd state(double t) const {
        const Piece& p = piece_at(t);
        return horner(p.x, t - p.t_right);
    }
    Eigen::MatrixXd sensitivity(double t) const {
        const Piece& p = piece_at(t);
        return horner(p.s, t - p.t_right);
    }
private:
    
// <<Find the step that contains a time>>
#line 603 "lit/sundials.nw"
const Piece& piece_at(double t) const {
    if (pieces_.empty())
        throw IntegrationSetupError("verimob::DenseOutput: empty (set CvodeSettings::dense)");
    if (!(t >= t_begin() && t <= t_end()))
        throw IntegrationSetupError("verimob::DenseOutput: t = " + std::to_string(t) + " outside [" +
                                    std::to_string(t_begin()) + ", " + std::to_string(t_end()) + "]");
    const auto it = std::lower_bound(pieces_.begin(), pieces_.end(), t,
                                     [](const Piece& p, double v) { return p.t_right < v; });
    return *it;
}
#line 591 "lit/sundials.nw"
    template <class M>
    static M horner(const std::vector<M>& c, double dt) {
        if (c.empty()) throw IntegrationSetupError("verimob::DenseOutput: no sensitivities were recorded");
        M r = c.back();
        for (std::size_t k = c.size() - 1; k-- > 0;) r = (r * dt + c[k]).eval();
        return r;
    }
    std::vector<Piece> pieces_;
};
// <<Define the trajectory>>
#line 536 "lit/sundials.nw"
struct CvodeStatistics {
    long steps = 0, rhs_evals = 0, rhs_evals_for_jacobian = 0, jacobian_evals = 0;
    long linear_setups = 0, error_test_failures = 0;
    long nonlinear_iterations = 0, nonlinear_convergence_failures = 0;
    long sensitivity_rhs_evals = 0;
    int last_order = 0;
    double last_step = 0.0;
};

struct Trajectory {
    std::vector<std::string> state_names;
    std::vector<std::string> sensitivity_labels;     // one per sensitivity: "m1", "psi1_0"
    std::vector<double> t;
    std::vector<Eigen::VectorXd> x;                  // x[k] = x(t[k])
    std::vector<Eigen::MatrixXd> s;                  // s[k](i, j) = d x_i / d p_j at t[k]; empty if none
    CvodeStatistics stats;
    DenseOutput dense;                               // empty unless CvodeSettings::dense
    std::vector<std::string> warnings;               // CVODE's warnings, in order
    
// <<Write a trajectory as CSV>>
#line 621 "lit/sundials.nw"
std::string csv_header() const {
    std::string h = "t";
    for (const auto& n : state_names) h += "," + n;
    for (const auto& p : sensitivity_labels)
        for (const auto& n : state_names) h += ",d" + n + "/d" + p;
    return h;
}
void write_csv(std::ostream& os) const {
    char buf[32];
    auto put = [&](double v) { std::snprintf(buf, sizeof buf, "%.17g", v); os << buf; };
    os << csv_header() << "\n";
    for (std::size_t k = 0; k < t.size(); ++k) {
        put(t[k]);
        for (Eigen::Index i = 0; i < x[k].size(); ++i) { os << ","; put(x[k](i)); }
        if (!s.empty())
            for (Eigen::Index j = 0; j < s[k].cols(); ++j)
                for (Eigen::Index i = 0; i < s[k].rows(); ++i) { os << ","; put(s[k](i, j)); }
        os << "\n";
    }
}
void write_csv(const std::string& path) const {
    std::ofstream f(path);
    if (!f) throw std::runtime_error("verimob::Trajectory: cannot write " + path);
    write_csv(f);
    if (!f) throw std::runtime_error("verimob::Trajectory: error writing " + path);
}
#line 555 "lit/sundials.nw"
};

#line 77 "lit/sundials.nw"
namespace cvode_detail {
// <<Check the settings>>
#line 664 "lit/sundials.nw"
inline void check_settings(const CvodeSettings& s) {
    auto bad = [](const std::string& m) { throw IntegrationSetupError("verimob::integrate: " + m); };
    
// <<Check that the settings' enumerators are of their enumerations>>
#line 694 "lit/sundials.nw"
if (s.method != Method::Adams && s.method != Method::BDF)
    bad("method = " + std::to_string(static_cast<int>(s.method)) + " is neither Adams nor BDF");
if (s.jacobian != JacobianSource::AD && s.jacobian != JacobianSource::DifferenceQuotient)
    bad("jacobian = " + std::to_string(static_cast<int>(s.jacobian)) + " is neither AD nor DifferenceQuotient");
if (s.iteration != Iteration::Newton && s.iteration != Iteration::FixedPoint)
    bad("iteration = " + std::to_string(static_cast<int>(s.iteration)) + " is neither Newton nor FixedPoint");
#line 667 "lit/sundials.nw"
    if (!(std::isfinite(s.rtol) && s.rtol >= 0.0 && s.rtol < 1.0))
        bad("relative tolerance rtol = " + number(s.rtol) + " must be finite and in [0, 1)");
    if (s.rtol > 0.0 && s.rtol < 1e-15)
        bad("relative tolerance rtol = " + number(s.rtol) +
            " is below 1e-15, more than double precision can deliver");
    if (!(std::isfinite(s.atol) && s.atol > 0.0))
        bad("absolute tolerance atol = " + number(s.atol) + " must be finite and positive");
    const int q_max = s.method == Method::Adams ? 12 : 5;
    if (s.max_order < 0 || s.max_order > q_max)
        bad("max_order = " + std::to_string(s.max_order) + " outside [0, " + std::to_string(q_max) + "]");
    if (s.max_steps <= 0) bad("max_steps = " + std::to_string(s.max_steps) + " must be positive");
    if (!(std::isfinite(s.max_step) && s.max_step >= 0.0))
        bad("max_step = " + number(s.max_step) + " must be finite and not negative (0: unbounded)");
    if (!(std::isfinite(s.min_step) && s.min_step >= 0.0))
        bad("min_step = " + number(s.min_step) + " must be finite and not negative");
    if (s.max_step > 0.0 && s.min_step > s.max_step)
        bad("min_step = " + number(s.min_step) + " exceeds max_step = " + number(s.max_step));
    if (s.max_error_test_failures < 1)
        bad("max_error_test_failures = " + std::to_string(s.max_error_test_failures) +
            " must be at least 1");
}
// <<Check the output request>>
#line 706 "lit/sundials.nw"
inline void check_output(const Output& out, double t0) {
    auto bad = [](const std::string& m) { throw IntegrationSetupError("verimob::integrate: " + m); };
    if (!std::isfinite(t0)) bad("initial time t0 = " + number(t0) + " is not finite");
    if (out.is_every_step()) {
        if (!(std::isfinite(out.t_end()) && out.t_end() > t0))
            bad("final time " + number(out.t_end()) + " must be finite and after t0 = " + number(t0));
        return;
    }
    const auto& t = out.times();
    if (t.empty()) bad("the list of output times is empty");
    for (std::size_t k = 0; k < t.size(); ++k) {
        const std::string which = "output time t[" + std::to_string(k) + "] = " + number(t[k]);
        if (!std::isfinite(t[k])) bad(which + " is not finite");
        if (t[k] < t0) bad(which + " lies before t0 = " + number(t0) + " (CVODE integrates forward here)");
        if (k > 0 && !(t[k] > t[k - 1]))
            bad(which + " does not follow t[" + std::to_string(k - 1) + "] = " + number(t[k - 1]) +
                " (times must increase strictly)");
    }
    if (!(t.back() > t0))
        bad("the last output time " + number(t.back()) + " must lie after t0 = " + number(t0));
}
// <<Check the initial state>>
#line 769 "lit/sundials.nw"
inline void check_initial_state(const Eigen::VectorXd& x0, int n) {
    if (x0.size() != n)
        throw IntegrationSetupError("verimob::integrate: initial state has " + std::to_string(x0.size()) +
                                    " components, the system " + std::to_string(n));
    for (Eigen::Index i = 0; i < x0.size(); ++i)
        if (!std::isfinite(x0(i)))
            throw IntegrationSetupError("verimob::integrate: initial state component " + std::to_string(i) +
                                        " is " + number(x0(i)));
}
// <<Resolve the sensitivities to indices>>
#line 737 "lit/sundials.nw"
struct ResolvedSensitivity {
    int parameter = -1;       // index into p, or -1
    int initial_state = -1;   // index into x0, or -1
    int seed = -1;            // position among the seeded parameters, or -1
};

template <class Sys>
std::pair<std::vector<ResolvedSensitivity>, std::vector<int>>
resolve_sensitivities(const Sys& sys, const std::vector<SensitivityOf>& sens) {
    std::vector<ResolvedSensitivity> r;
    std::vector<int> seeded;                               // distinct parameter indices, in order
    for (const auto& s : sens) {
        ResolvedSensitivity rs;
        if (s.kind == SensitivityOf::Kind::InitialValue) {
            rs.initial_state = sys.state_index(s.name);
        } else {
            rs.parameter = sys.parameter_index(s.name);
            const auto it = std::find(seeded.begin(), seeded.end(), rs.parameter);
            rs.seed = static_cast<int>(it - seeded.begin());
            if (it == seeded.end()) seeded.push_back(rs.parameter);
        }
        for (const auto& q : r)
            if (q.parameter == rs.parameter && q.initial_state == rs.initial_state)
                throw IntegrationSetupError("verimob::integrate: sensitivity with respect to " + s.label() +
                                            " asked for twice");
        r.push_back(rs);
    }
    return {r, seeded};
}
// <<Own the SUNDIALS objects of one integration>>
#line 791 "lit/sundials.nw"
class Session {
public:
    explicit Session(int n) {
        if (SUNContext_Create(nullptr, &ctx) != 0)
            throw std::runtime_error("verimob::integrate: SUNContext_Create failed");
        y = N_VNew_Serial(n, ctx);
        if (!y) throw std::runtime_error("verimob::integrate: N_VNew_Serial failed");
    }
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;
    ~Session() {
        if (mem) CVodeFree(&mem);
        if (nls_sens) SUNNonlinSolFree(nls_sens);
        if (nls) SUNNonlinSolFree(nls);
        if (ls) SUNLinSolFree(ls);
        if (A) SUNMatDestroy(A);
        for (N_Vector* v : {yS, yS_out}) if (v) N_VDestroyVectorArray(v, ns);
        if (y_out) N_VDestroy(y_out);
        if (y) N_VDestroy(y);
        SUNContext_Free(&ctx);
    }
    SUNContext ctx = nullptr;
    N_Vector y = nullptr, y_out = nullptr;
    N_Vector *yS = nullptr, *yS_out = nullptr;
    int ns = 0;
    SUNMatrix A = nullptr;
    SUNLinearSolver ls = nullptr;
    SUNNonlinearSolver nls = nullptr, nls_sens = nullptr;
    void* mem = nullptr;
};
// <<Keep the state of the callbacks>>
#line 836 "lit/sundials.nw"
template <class Sys>
struct Callbacks {
    const Sys& sys;
    int n;
    Eigen::VectorXd p;                             // nominal parameters
    std::vector<ResolvedSensitivity> sens;
    std::vector<int> seeded;                       // parameters seeded as AD directions n, n+1, ...
    std::exception_ptr failure;                    // what a callback threw
    std::string failure_where;
    double failure_t = 0.0;
    std::string nonfinite_where;                   // last callback that returned NaN or inf
    double nonfinite_t = 0.0;
    std::string last_message;                      // SUNDIALS' last error message
    std::vector<std::string> warnings;
};

template <class Sys, class Body>
int guarded(Callbacks<Sys>& c, const char* where, double t, Body body) noexcept {
    try {
        if (body()) return 0;
        c.nonfinite_where = where;
        c.nonfinite_t = t;
        return 1;
    } catch (...) {
        c.failure = std::current_exception();
        c.failure_where = where;
        c.failure_t = t;
        return -1;
    }
}
// <<Keep SUNDIALS' messages>>
#line 872 "lit/sundials.nw"
template <class Sys>
void keep_message(int error_code, const char* module, const char* function, char* msg,
    void* user) {
    auto& c = *static_cast<Callbacks<Sys>*>(user);
    const std::string text = std::string(module ? module : "") + "::" + (function ? function : "") + ": " +
                             (msg ? msg : "");
    if (error_code == CV_WARNING) c.warnings.push_back(text);
    else c.last_message = text;
}
// <<Evaluate the right-hand side for CVODE>>
#line 887 "lit/sundials.nw"
inline Eigen::Map<Eigen::VectorXd> as_eigen(N_Vector v) {
    return {N_VGetArrayPointer(v), static_cast<Eigen::Index>(N_VGetLength(v))};
}

template <class Sys>
int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto& c = *static_cast<Callbacks<Sys>*>(user);
    return guarded(c, "the right-hand side", t, [&] {
        const Eigen::VectorXd f = c.sys(Eigen::VectorXd(as_eigen(y)), static_cast<double>(t),
            c.p);
        if (f.size() != c.n)
            throw std::length_error("the right-hand side returned " + std::to_string(f.size()) +
                                    " components instead of " + std::to_string(c.n));
        as_eigen(ydot) = f;
        return f.allFinite();
    });
}
// <<Differentiate the system with respect to states and seeded parameters>>
#line 914 "lit/sundials.nw"
template <class Sys>
Eigen::MatrixXd jacobian_xp(const Callbacks<Sys>& c, const Eigen::VectorXd& x, double t,
                            bool with_parameters) {
    const int n = c.n, m = with_parameters ? static_cast<int>(c.seeded.size()) : 0;
    Eigen::VectorXd z(n + m);
    z.head(n) = x;
    for (int j = 0; j < m; ++j) z(n + j) = c.p(c.seeded[j]);
    const auto g = [&](const auto& zz) {
        using U = typename std::decay_t<decltype(zz)>::Scalar;
        VectorX<U> pp = c.p.template cast<U>();
        for (int j = 0; j < m; ++j) pp(c.seeded[j]) = zz(n + j);
        return VectorX<U>(c.sys(VectorX<U>(zz.head(n)), U(t), pp));
    };
    Eigen::MatrixXd J = value_and_jacobian(g, z).second;
    if (J.rows() != n || J.cols() != n + m)
        throw std::length_error("the Jacobian has the wrong size");
    return J;
}
// <<Evaluate the Jacobian by forward AD>>
#line 935 "lit/sundials.nw"
template <class Sys>
int jacobian(sunrealtype t, N_Vector y, N_Vector, SUNMatrix Jac, void* user, N_Vector, N_Vector,
    N_Vector) {
    auto& c = *static_cast<Callbacks<Sys>*>(user);
    return guarded(c, "the Jacobian", t, [&] {
        const Eigen::MatrixXd J = jacobian_xp(c, as_eigen(y), static_cast<double>(t), false);
        for (int j = 0; j < c.n; ++j)
            for (int i = 0; i < c.n; ++i) SM_ELEMENT_D(Jac, i, j) = J(i, j);
        return J.allFinite();
    });
}
// <<Evaluate the sensitivity right-hand sides by forward AD>>
#line 953 "lit/sundials.nw"
template <class Sys>
int sensitivity_rhs(int ns, sunrealtype t, N_Vector y, N_Vector, N_Vector* yS, N_Vector* ySdot,
    void* user,
                    N_Vector, N_Vector) {
    auto& c = *static_cast<Callbacks<Sys>*>(user);
    return guarded(c, "the sensitivity right-hand side", t, [&] {
        const Eigen::MatrixXd J = jacobian_xp(c, as_eigen(y), static_cast<double>(t), true);
        bool finite = J.allFinite();
        for (int j = 0; j < ns; ++j) {
            auto sdot = as_eigen(ySdot[j]);
            sdot = J.leftCols(c.n) * as_eigen(yS[j]);
            if (c.sens[j].seed >= 0) sdot += J.col(c.n + c.sens[j].seed);
            finite = finite && sdot.allFinite();
        }
        return finite;
    });
}
// <<Map a CVODE failure to an exception>>
#line 980 "lit/sundials.nw"
inline std::string flag_name(int flag) {
    char* s = CVodeGetReturnFlagName(flag);
    std::string r = s ? s : "unknown flag";
    std::free(s);                                   // SUNDIALS allocates the name
    return r;
}
inline std::string what_of(const std::exception_ptr& e) {
    try { std::rethrow_exception(e); }
    catch (const std::exception& x) { return x.what(); }
    catch (...) { return "an exception not derived from std::exception"; }
}

template <class Sys>
[[noreturn]] void fail(void* mem, int flag, const Callbacks<Sys>& c, const std::string& what) {
    sunrealtype t = std::numeric_limits<double>::quiet_NaN();
    CVodeGetCurrentTime(mem, &t);
    std::string m = "verimob::integrate: CVODE failed at t = " + number(t) + " (" + flag_name(flag) + "): " +
                    what;
    if (!c.last_message.empty()) m += "; SUNDIALS says: " + c.last_message;
    if (c.failure)
        m += "; " + c.failure_where + " threw at t = " + number(c.failure_t) + ": " + what_of(c.failure);
    else if (!c.nonfinite_where.empty())
        m += "; " + c.nonfinite_where + " returned a non-finite value at t = " + number(c.nonfinite_t);
    throw IntegrationError(m, t, flag, flag_name(flag), c.failure);
}

inline void check_flag(int flag, const char* call) {
    if (flag < 0)
        throw std::runtime_error(std::string("verimob::integrate: ") + call + " failed: " + flag_name(flag));
}
#line 90 "lit/sundials.nw"
}  // namespace cvode_detail

// <<Integrate an ODE system with CVODES>>
#line 1191 "lit/sundials.nw"
template <class Sys>
Trajectory integrate(const Sys& sys, const Eigen::VectorXd& x0, double t0, const Output& out,
                     const CvodeSettings& settings = {},
                     const std::vector<SensitivityOf>& sensitivities = {}) {
    using namespace cvode_detail;
    const int n = sys.dim();
    check_settings(settings);
    check_output(out, t0);
    check_initial_state(x0, n);
    auto [resolved, seeded] = resolve_sensitivities(sys, sensitivities);
    const int ns = static_cast<int>(resolved.size());
    const double t_end = out.t_end();
    Callbacks<Sys> cb{sys, n, sys.nominal_parameters(), std::move(resolved), std::move(seeded),
                      {}, {}, 0.0, {}, 0.0, {}, {}};
    Trajectory traj;
    traj.state_names = sys.state_names();
    for (const auto& q : sensitivities) traj.sensitivity_labels.push_back(q.label());
    Session s(n);
    s.y_out = N_VClone(s.y);
    
// <<Set CVODE up for the system>>
#line 1021 "lit/sundials.nw"
s.mem = CVodeCreate(settings.method == Method::Adams ? CV_ADAMS : CV_BDF, s.ctx);
if (!s.mem) throw std::runtime_error("verimob::integrate: CVodeCreate failed");
as_eigen(s.y) = x0;
check_flag(CVodeInit(s.mem, rhs<Sys>, t0, s.y), "CVodeInit");
check_flag(CVodeSetUserData(s.mem, &cb), "CVodeSetUserData");
check_flag(CVodeSetErrHandlerFn(s.mem, keep_message<Sys>, &cb), "CVodeSetErrHandlerFn");
check_flag(CVodeSStolerances(s.mem, settings.rtol, settings.atol), "CVodeSStolerances");
check_flag(CVodeSetMaxNumSteps(s.mem, -1), "CVodeSetMaxNumSteps");   // we count steps ourselves
if (settings.max_order > 0) check_flag(CVodeSetMaxOrd(s.mem, settings.max_order),
    "CVodeSetMaxOrd");
if (settings.max_step > 0) check_flag(CVodeSetMaxStep(s.mem, settings.max_step),
    "CVodeSetMaxStep");
if (settings.min_step > 0) check_flag(CVodeSetMinStep(s.mem, settings.min_step),
    "CVodeSetMinStep");
check_flag(CVodeSetMaxErrTestFails(s.mem, settings.max_error_test_failures),
    "CVodeSetMaxErrTestFails");
check_flag(CVodeSetStopTime(s.mem, t_end), "CVodeSetStopTime");
if (settings.iteration == Iteration::Newton) {
    s.A = SUNDenseMatrix(n, n, s.ctx);
    s.ls = SUNLinSol_Dense(s.y, s.A, s.ctx);
    if (!s.A || !s.ls) throw std::runtime_error("verimob::integrate: cannot create the linear solver");
    check_flag(CVodeSetLinearSolver(s.mem, s.ls, s.A), "CVodeSetLinearSolver");
    if (settings.jacobian == JacobianSource::AD)
        check_flag(CVodeSetJacFn(s.mem, jacobian<Sys>), "CVodeSetJacFn");
} else {
    s.nls = SUNNonlinSol_FixedPoint(s.y, 0, s.ctx);
    if (!s.nls) throw std::runtime_error("verimob::integrate: cannot create the fixed-point solver");
    check_flag(CVodeSetNonlinearSolver(s.mem, s.nls), "CVodeSetNonlinearSolver");
}
#line 1211 "lit/sundials.nw"
    
// <<Set up the forward sensitivities>>
#line 1061 "lit/sundials.nw"
if (ns > 0) {
    s.ns = ns;
    s.yS = N_VCloneVectorArray(ns, s.y);
    s.yS_out = N_VCloneVectorArray(ns, s.y);
    if (!s.yS || !s.yS_out) throw std::runtime_error("verimob::integrate: no memory for the sensitivities");
    for (int j = 0; j < ns; ++j) {
        as_eigen(s.yS[j]).setZero();
        if (cb.sens[j].initial_state >= 0) as_eigen(s.yS[j])(cb.sens[j].initial_state) = 1.0;
    }
    check_flag(CVodeSensInit(s.mem, ns, CV_STAGGERED, sensitivity_rhs<Sys>, s.yS),
        "CVodeSensInit");
    std::vector<sunrealtype> atol_s(ns, settings.atol);
    check_flag(CVodeSensSStolerances(s.mem, settings.rtol, atol_s.data()),
        "CVodeSensSStolerances");
    check_flag(CVodeSetSensErrCon(s.mem, SUNTRUE), "CVodeSetSensErrCon");
    if (settings.iteration == Iteration::FixedPoint) {
        s.nls_sens = SUNNonlinSol_FixedPointSens(ns, s.yS[0], 0, s.ctx);
        if (!s.nls_sens) throw std::runtime_error("verimob::integrate: no sensitivity fixed-point solver");
        check_flag(CVodeSetNonlinearSolverSensStg(s.mem, s.nls_sens),
            "CVodeSetNonlinearSolverSensStg");
    }
}
#line 1212 "lit/sundials.nw"
    
// <<Record outputs and dense pieces>>
#line 1133 "lit/sundials.nw"
auto sens_matrix = [&](N_Vector* v) {
    Eigen::MatrixXd S(n, ns);
    for (int j = 0; j < ns; ++j) S.col(j) = as_eigen(v[j]);
    return S;
};
auto record = [&](double tk, N_Vector y, N_Vector* yS) {
    traj.t.push_back(tk);
    traj.x.emplace_back(as_eigen(y));
    if (ns > 0) traj.s.push_back(sens_matrix(yS));
};
auto record_dense = [&](double tn) {
    int q = 0;
    sunrealtype h = 0.0;
    check_flag(CVodeGetLastOrder(s.mem, &q), "CVodeGetLastOrder");
    check_flag(CVodeGetLastStep(s.mem, &h), "CVodeGetLastStep");
    DenseOutput::Piece piece{tn - h, tn, {}, {}};
    double factorial = 1.0;
    for (int k = 0; k <= q; ++k) {
        if (k > 0) factorial *= k;
        check_flag(CVodeGetDky(s.mem, tn, k, s.y_out), "CVodeGetDky");
        piece.x.emplace_back(as_eigen(s.y_out) / factorial);
        if (ns > 0) {
            check_flag(CVodeGetSensDky(s.mem, tn, k, s.yS_out), "CVodeGetSensDky");
            piece.s.push_back(sens_matrix(s.yS_out) / factorial);
        }
    }
    traj.dense.append(std::move(piece));
};
#line 1213 "lit/sundials.nw"
    
// <<Step to the end, recording the outputs>>
#line 1098 "lit/sundials.nw"
std::size_t next = 0;                                // next requested output
const auto& times = out.times();
if (out.is_every_step() || times.front() == t0) {
    record(t0, s.y, s.yS);
    next = out.is_every_step() ? 0 : 1;
}
sunrealtype t = t0;
while (t < t_end) {
    const int flag = CVode(s.mem, t_end, s.y, &t, CV_ONE_STEP);
    if (flag < 0) fail(s.mem, flag, cb, "the step failed");
    long steps = 0;
    CVodeGetNumSteps(s.mem, &steps);
    if (steps >= settings.max_steps && t < t_end)
        fail(s.mem, CV_TOO_MUCH_WORK, cb,
             std::to_string(steps) + " steps (max_steps) taken before reaching t = " + number(t_end));
    if (settings.dense) record_dense(t);
    if (out.is_every_step()) {
        check_flag(ns > 0 ? CVodeGetSens(s.mem, &t, s.yS_out) : 0, "CVodeGetSens");
        record(t, s.y, s.yS_out);
    }
    for (; !out.is_every_step() && next < times.size() && times[next] <= t; ++next) {
        check_flag(CVodeGetDky(s.mem, times[next], 0, s.y_out), "CVodeGetDky");
        if (ns > 0) check_flag(CVodeGetSensDky(s.mem, times[next], 0, s.yS_out),
            "CVodeGetSensDky");
        record(times[next], s.y_out, s.yS_out);
    }
}
#line 1214 "lit/sundials.nw"
    
// <<Collect the statistics of the integration>>
#line 1167 "lit/sundials.nw"
CvodeStatistics& st = traj.stats;
CVodeGetNumSteps(s.mem, &st.steps);
CVodeGetNumRhsEvals(s.mem, &st.rhs_evals);
CVodeGetNumErrTestFails(s.mem, &st.error_test_failures);
CVodeGetNumNonlinSolvIters(s.mem, &st.nonlinear_iterations);
CVodeGetNumNonlinSolvConvFails(s.mem, &st.nonlinear_convergence_failures);
CVodeGetLastOrder(s.mem, &st.last_order);
CVodeGetLastStep(s.mem, &st.last_step);
if (settings.iteration == Iteration::Newton) {
    CVodeGetNumLinSolvSetups(s.mem, &st.linear_setups);
    CVodeGetNumJacEvals(s.mem, &st.jacobian_evals);
    CVodeGetNumLinRhsEvals(s.mem, &st.rhs_evals_for_jacobian);
}
if (ns > 0) CVodeGetSensNumRhsEvals(s.mem, &st.sensitivity_rhs_evals);
traj.warnings = cb.warnings;
#line 1215 "lit/sundials.nw"
    return traj;
}
// <<Compute the reference uncertainty>>
#line 1229 "lit/sundials.nw"
inline Interval reference_uncertainty(const Trajectory& tr, std::size_t k, int i,
                                      const std::vector<Interval>& p) {
    if (tr.s.empty() || p.size() != tr.sensitivity_labels.size())
        throw IntegrationSetupError("verimob::reference_uncertainty: need one interval per sensitivity (" +
                                    std::to_string(tr.sensitivity_labels.size()) + "), got " +
                                    std::to_string(p.size()));
    Interval u(0.0);
    for (std::size_t j = 0; j < p.size(); ++j)
        u += Interval(tr.s[k](i, static_cast<Eigen::Index>(j))) * p[j];
    return u;
}

inline Interval linearized_range(const Trajectory& tr, std::size_t k, int i,
                                 const std::vector<Interval>& p) {
    std::vector<Interval> centred;
    for (const auto& pj : p) centred.push_back(pj - mid(pj));
    return Interval(tr.x[k](i)) + reference_uncertainty(tr, k, i, centred);
}
#line 94 "lit/sundials.nw"
}  // namespace verimob
