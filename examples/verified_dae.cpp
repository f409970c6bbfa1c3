// Tangled from lit/verifieddae.nw by notangle; do not edit: edit lit/verifieddae.nw and run make tangle.
#line 2873 "lit/verifieddae.nw"
// examples/verified_dae.cpp — the verified DAE integrator on the pendulum (point data, an uncertain
// angle) and on the planar four-bar beside the verified ODE route (lit/verifieddae.nw).
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>
#include "verimob/idas.hpp"
#include "verimob/models/four_bar.hpp"
#include "verimob/models/four_bar_dae.hpp"
#include "verimob/models/spatial_four_bar_dae.hpp"
#include "verimob/sundials_models.hpp"
#include "verimob/verified_dae.hpp"
#include "support/book_values.hpp"
using namespace verimob;
// <<Run the pendulum from an initial angle>>
#line 2912 "lit/verifieddae.nw"
double pendulum_period(double phi0) {
    double a = 1.0, b = std::cos(phi0 / 2);              // k' = cos(phi0 / 2)
    for (int n = 0; n < 8; ++n) { const double an = (a + b) / 2; b = std::sqrt(a * b); a = an; }
    return 4 * (std::numbers::pi / (2 * a)) / std::sqrt(9.81);
}
VerifiedDaeResult pendulum(const Interval& phi, double T, int periods, int pieces, BasisKind basis,
                           bool taylor_models = false, bool plain = false) {
    VerifiedDaeOptions o;
    if (plain) o.stabilisation = {};                     // the plain underlying ODE, g'' = 0
    for (int k = 1; k <= 4 * periods; ++k) o.outputs.push_back(k * (T / 4));
    o.max_pieces = o.initial_pieces = pieces;
    o.ode.basis = basis;
    MechanicalInitialSet x0{IVector(2), IVector(2), {true, false}, {true, false}};
    x0.q << sin(phi), Interval(std::cos(mid(phi)));
    x0.v << Interval(0.0), Interval(0.0);
    const VerifiedDaeIntegrator<CartesianPendulum> solver(CartesianPendulum{}, o);
    return taylor_models ? solver.integrate_with_taylor_models(x0, 0.0, o.outputs.back())
                         : solver.integrate(x0, 0.0, o.outputs.back());
}
double max_width(const IVector& x) {
    double w = 0.0;
    for (Eigen::Index i = 0; i < x.size(); ++i) w = std::max(w, width(x(i)));
    return w;
}
// <<Measure the pendulum with point data>>
#line 2939 "lit/verifieddae.nw"
void pendulum_point(verimob::book::BookValues& values) {
    const double T = pendulum_period(1.0);
    const VerifiedDaeResult r = pendulum(Interval(1.0), T, 10, 1, BasisKind::QR);
    if (!r.completed()) throw std::runtime_error("verified_dae: the pendulum stopped: " + r.message);
    r.write_csv("pendulum.csv");
    const VerifiedDaeResult plain = pendulum(Interval(1.0), T, 10, 1, BasisKind::QR, false, true);
    if (!plain.completed()) throw std::runtime_error("verified_dae: the plain pendulum stopped: " + plain.message);
    std::ofstream csv("pendulum_widths.csv");
    csv << "t,ode,state,lambda,plain\n";
    for (std::size_t k = 0; k < r.outputs.size(); ++k) {
        const VerifiedDaeOutput& o = r.outputs[k];
        csv << o.t << ',' << max_width(o.ode) << ',' << max_width(o.state) << ',' << max_width(o.lambda) << ','
            << max_width(plain.outputs[k].state) << '\n';
    }
    values.number("plain-width-T", max_width(plain.outputs[3].state), "%.1e");
    values.number("plain-width-10T", max_width(plain.outputs.back().state), "%.1e");
    values.number("plain-cpu-per-period", plain.cpu_seconds / 10, "%.2f");
    values.number("plain-steps", double(plain.ode.pieces.front().steps.size()), "%.0f");
    values.number("plain-gain-10T", max_width(plain.outputs.back().state) / max_width(r.outputs.back().state), "%.0f");
    std::printf("verified_dae: pendulum, point data, 10 periods: width at T %.2e, at 10T %.2e, %.3f s of CPU per period"
                " (plain underlying ODE: %.2e, %.2e, %.3f s)\n", max_width(r.outputs[3].state),
                max_width(r.outputs.back().state), r.cpu_seconds / 10, max_width(plain.outputs[3].state),
                max_width(plain.outputs.back().state), plain.cpu_seconds / 10);
    values.number("period", T, "%.4f");
    values.number("width-T", max_width(r.at(r.outputs[3].t).state), "%.1e");
    values.number("width-10T", max_width(r.outputs.back().state), "%.1e");
    values.number("ode-width-T", max_width(r.outputs[3].ode), "%.1e");
    values.number("ode-width-10T", max_width(r.outputs.back().ode), "%.1e");
    values.number("lambda-width-10T", max_width(r.outputs.back().lambda), "%.1e");
    values.number("cpu-per-period", r.cpu_seconds / 10, "%.2f");
    values.number("steps", double(r.ode.pieces.front().steps.size()), "%.0f");
    double ratio = 1.0;                                 // the strongest narrowing by the contraction
    for (const VerifiedDaeOutput& o : r.outputs)
        for (Eigen::Index i = 0; i < o.state.size(); ++i)
            if (width(o.ode(i)) > 0.0) ratio = std::min(ratio, width(o.state(i)) / width(o.ode(i)));
    values.number("contraction-ratio", ratio, "%.1e");
    const VerifiedDaeResult identity = pendulum(Interval(1.0), T, 10, 1, BasisKind::Identity);
    values.number("identity-breakdown", identity.t_reached, "%.2f");
}
// <<Evaluate the pendulum's closed form in double>>
#line 3047 "lit/verifieddae.nw"
std::array<double, 4> pendulum_state(double phi0, double t) {        // x, y, x', y' at t, from rest at phi0
    const double k = std::sin(phi0 / 2), omega = std::sqrt(9.81);
    std::vector<double> a{1.0}, c{k};
    double b = std::cos(phi0 / 2);
    while (std::fabs(c.back()) > 1e-17 && c.size() < 12) {
        const double an = a.back();
        c.push_back((an - b) / 2);
        a.push_back((an + b) / 2);
        b = std::sqrt(an * b);
    }
    const int N = int(a.size()) - 1;
    const double K = std::numbers::pi / (2 * a.back());
    double phi = std::ldexp(a.back() * (K - omega * t), N);
    for (int n = N; n >= 1; --n) phi = (phi + std::asin(c[std::size_t(n)] * std::sin(phi) / a[std::size_t(n)])) / 2;
    const double theta = 2 * std::asin(k * std::sin(phi)), thetad = -2 * k * omega * std::cos(phi);
    return {std::sin(theta), std::cos(theta), std::cos(theta) * thetad, -std::sin(theta) * thetad};
}
double sampled_spread(const Interval& phi, double t) {
    std::array<double, 4> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (int k = 0; k <= 40; ++k) {
        const std::array<double, 4> x = pendulum_state(phi.lower() + k * (phi.upper() - phi.lower()) / 40, t);
        for (std::size_t i = 0; i < 4; ++i) {
            lo[i] = std::min(lo[i], x[i]);
            hi[i] = std::max(hi[i], x[i]);
        }
    }
    double w = 0.0;
    for (std::size_t i = 0; i < 4; ++i) w = std::max(w, hi[i] - lo[i]);
    return w;
}
#line 3081 "lit/verifieddae.nw"
void pendulum_curve(verimob::book::BookValues& values, const Interval& Phi, double T, bool full) {
    const int periods = full ? 20 : 10;
    VerifiedDaeOptions o;
    for (int k = 1; k <= 4 * periods; ++k) o.outputs.push_back(k * (T / 4));
    const TaylorModel theta = TaylorModel::variable(o.taylor_models.order, 2, 0, Phi);
    const TaylorModel zero = TaylorModel::constant(o.taylor_models.order, 2, Interval(0.0));
    MechanicalInitialCurve x0{VectorX<TaylorModel>(2), VectorX<TaylorModel>(2), {true, false}, {true, false}};
    x0.q << sin(theta), cos(theta);                      // y: a guess, determined by the proof
    x0.v << zero, zero;
    const VerifiedDaeResult r =
        VerifiedDaeIntegrator<CartesianPendulum>(CartesianPendulum{}, o).integrate_with_taylor_models(x0, 0.0, o.outputs.back());
    std::printf("verified_dae: the curve route over %d periods: t = %.3f reached in %.1f s of CPU: %s\n", periods,
                r.t_reached, r.cpu_seconds, r.message.c_str());
    if (!full && !r.completed()) throw std::runtime_error("verified_dae: the curve route stopped: " + r.message);
    VerifiedDaeOptions plain = o;
    plain.stabilisation = {};
    plain.outputs.resize(40);                            // ten periods
    const VerifiedDaeResult p = VerifiedDaeIntegrator<CartesianPendulum>(CartesianPendulum{}, plain)
                                    .integrate_with_taylor_models(x0, 0.0, plain.outputs.back());
    values.number("set-curve-plain-reached", p.t_reached, "%.2f");
    
// <<Write the widths of the curve route against the sampled spread>>
#line 3106 "lit/verifieddae.nw"
std::ofstream csv("pendulum_set_curve.csv");
csv << "t,ode,state,spread\n";
double ratio = 0.0;
for (const VerifiedDaeOutput& out : r.outputs) {
    const double spread = sampled_spread(Phi, out.t);
    ratio = std::max(ratio, max_width(out.state) / spread);
    csv << out.t << ',' << max_width(out.ode) << ',' << max_width(out.state) << ',' << spread << '\n';
    if (&out == &r.outputs.back() || &out == &r.outputs[std::min<std::size_t>(3, r.outputs.size() - 1)])
        std::printf("verified_dae: curve route at t = %.3f: width %.3e, sampled spread %.3e\n", out.t,
                    max_width(out.state), spread);
}
const auto w = [&](std::size_t k) { return k < r.outputs.size() ? max_width(r.outputs[k].state) : HUGE_VAL; };
values.number("set-curve-periods", periods, "%.0f");
values.number("set-curve-reached", r.t_reached, "%.2f");
values.number("set-curve-cpu", r.cpu_seconds, "%.1f");
values.number("set-curve-steps", double(r.ode.pieces.front().steps.size()), "%.0f");
values.number("set-curve-width-T", w(3), "%.1e");
values.number("set-curve-width-3T", w(11), "%.1e");
values.number("set-curve-width-end", r.outputs.empty() ? HUGE_VAL : max_width(r.outputs.back().state), "%.1e");
values.number("set-curve-spread-end", r.outputs.empty() ? HUGE_VAL : sampled_spread(Phi, r.outputs.back().t), "%.1e");
values.number("set-curve-ratio-max", ratio, "%.2f");
#line 3102 "lit/verifieddae.nw"
}
// <<Measure the pendulum over an uncertain angle>>
#line 2981 "lit/verifieddae.nw"
void write_widths(const VerifiedDaeResult& r, const std::string& path) {
    std::ofstream csv(path);
    csv << "t,ode,state\n";
    for (const VerifiedDaeOutput& o : r.outputs) csv << o.t << ',' << max_width(o.ode) << ',' << max_width(o.state) << '\n';
}
void pendulum_set(verimob::book::BookValues& values, bool full) {
    const double T = pendulum_period(1.0);
    const Interval Phi(1.0 - 1e-3, 1.0 + 1e-3);
    const int periods = 3;
    const VerifiedDaeResult one = pendulum(Phi, T, periods, 1, BasisKind::QR);
    values.number("set-breakdown", one.t_reached, "%.2f");
    const int pieces = 8;
    const VerifiedDaeResult r = pendulum(Phi, T, periods, pieces, BasisKind::QR);
    values.number("set-pieces", pieces, "%.0f");
    values.number("set-reached", r.t_reached, "%.2f");
    values.text("set-status", to_string(r.status));
    values.number("set-3T", 3 * T, "%.2f");
    values.number("set-cpu", r.cpu_seconds, "%.1f");
    const auto w = [&](std::size_t k) { return k < r.outputs.size() ? max_width(r.outputs[k].state) : HUGE_VAL; };
    values.number("set-width-quarter", w(0), "%.1e");
    values.number("set-width-half", w(1), "%.1e");
    values.number("set-width-T", w(3), "%.1e");
    write_widths(r, "pendulum_set_lohner.csv");
    
// <<Measure the pendulum over an uncertain angle by Taylor models>>
#line 3016 "lit/verifieddae.nw"
const int tm_periods = full ? 20 : 10;
const VerifiedDaeResult tm = pendulum(Phi, T, tm_periods, 1, BasisKind::QR, true);
std::printf("verified_dae: Taylor-model route over %d periods: t = %.3f reached in %.1f s of CPU: %s\n",
            tm_periods, tm.t_reached, tm.cpu_seconds, tm.message.c_str());
if (!full && !tm.completed()) throw std::runtime_error("verified_dae: the Taylor-model route stopped: " + tm.message);
const auto wt = [&](std::size_t k) { return k < tm.outputs.size() ? max_width(tm.outputs[k].state) : HUGE_VAL; };
values.number("set-tm-reached", tm.t_reached, "%.2f");
values.number("set-tm-cpu", tm.cpu_seconds, "%.1f");
values.number("set-tm-width-T", wt(3), "%.1e");
values.number("set-tm-width-3T", wt(11), "%.1e");
values.number("set-tm-width-10T", wt(39), "%.1e");
values.number("set-tm-spread-10T", sampled_spread(Phi, 10 * T), "%.1e");
values.number("set-tm-periods", tm_periods, "%.0f");
const VerifiedDaeResult tm_plain = pendulum(Phi, T, 10, 1, BasisKind::QR, true, true);
values.number("set-tm-plain-reached", tm_plain.t_reached, "%.2f");
values.number("set-tm-steps", double(tm.ode.pieces.front().steps.size()), "%.0f");
write_widths(tm, "pendulum_set_tm.csv");
#line 3005 "lit/verifieddae.nw"
    pendulum_curve(values, Phi, T, full);
}
// <<Compare the four-bar's DAE route with its ODE route>>
#line 3133 "lit/verifieddae.nw"
void four_bar(verimob::book::BookValues& values) {
    const double t_end = 10.0;
    VerifiedDaeOptions o;
    for (int k = 1; k <= 100; ++k) o.outputs.push_back(k * 0.1);
    const FourBarDaeModel dae_model;
    MechanicalInitialSet x0{IVector(2), IVector(2), {true, false}, {true, true}};
    x0.q << four_bar_initial_box()(0), Interval(0.76);
    x0.v << Interval(0.0), Interval(0.0);
    const VerifiedDaeResult dae = VerifiedDaeIntegrator<FourBarDaeModel>(dae_model, o).integrate(x0, 0.0, t_end);
    VerifiedDaeOptions po = o;
    po.stabilisation = {};                               // the plain underlying ODE, for comparison
    const VerifiedDaeResult plain = VerifiedDaeIntegrator<FourBarDaeModel>(dae_model, po).integrate(x0, 0.0, t_end);
    values.number("fourbar-plain-reached", plain.t_reached, "%.2f");
    values.number("fourbar-plain-cpu", plain.cpu_seconds, "%.1f");
    LohnerOptions lo = o.ode;
    lo.stop_at = o.outputs;
    const FourBarModel ode_model;
    const IvpResult ode = LohnerIntegrator<FourBarModel>(ode_model, lo).integrate(four_bar_initial_box(), 0.0, t_end);
    values.number("fourbar-dae-reached", dae.t_reached, "%.2f");
    values.text("fourbar-dae-status", to_string(dae.status));
    values.number("fourbar-dae-cpu", dae.cpu_seconds, "%.1f");
    values.number("fourbar-ode-reached", ode.t_reached, "%.2f");
    values.number("fourbar-ode-cpu", ode.cpu_seconds, "%.1f");
    
// <<Compare the widths of phi1 and check IDAS's solution>>
#line 3161 "lit/verifieddae.nw"
std::vector<double> times;
for (const VerifiedDaeOutput& out : dae.outputs) times.push_back(out.t);
// <<Run the floating-point routes of the four-bar at the outputs>>
#line 3204 "lit/verifieddae.nw"
Eigen::VectorXd q0(2), v0 = Eigen::VectorXd::Zero(2);
q0 << mid(dae.initial(0, 0)), mid(dae.initial(1, 0));
IdaSettings is;
is.rtol = is.atol = 1e-12;
const IdaTrajectory ida = integrate_mechanical(dae_model, q0, v0, 0.0, Output::at(times), is);
CvodeSettings cs;
cs.method = Method::Adams;
cs.rtol = cs.atol = 1e-14;
const Trajectory adams = integrate(ode_system(ode_model), mid(four_bar_initial_box()), 0.0, Output::at(times), cs);
DaetsSettings ds;
ds.tolerance = 1e-14;
const DaetsIntegrator<FourBarDaeModel> daets(dae_model, analyse_structure(dae_model).offsets, ds);
const FixedComponents crank_at_rest{{true, true}, {false, true}, {}};
const DaeTrajectory taylor = daets.integrate(0.0, PointJet<double>({{q0(0), 0.0}, {q0(1), 0.0}, {}}),
                                             DaeOutput::at(times), InitialValues::Guess, crank_at_rest);
#line 3164 "lit/verifieddae.nw"
std::ofstream table("four_bar.tex");
double worst = 0.0, at1 = HUGE_VAL, plain_worst = 0.0, ratios = 0.0;
std::size_t within2 = 0, compared = 0;
for (std::size_t k = 0; k < dae.outputs.size(); ++k) {
    const VerifiedDaeOutput& out = dae.outputs[k];
    if (out.t > ode.t_reached) continue;
    const double ratio = width(out.state(0)) / width(ode.at(out.t)(0));
    const double plain_w = k < plain.outputs.size() ? width(plain.outputs[k].state(0)) : HUGE_VAL;
    const double plain_ratio = plain_w / width(ode.at(out.t)(0));
    worst = std::max(worst, ratio);
    plain_worst = std::max(plain_worst, plain_ratio);
    ratios += std::log(ratio);
    ++compared;
    within2 += ratio <= 2.0;
    if (k == 9) at1 = ratio;
    if ((k + 1) % 10 == 0) {
        char row[200];
        std::snprintf(row, sizeof row, "%.1f & %.2e & %.2e & %.2f & %.2e & %.2f \\\\\n", out.t, width(out.state(0)),
                      width(ode.at(out.t)(0)), ratio, plain_w, plain_ratio);
        table << row;
    }
}
values.number("fourbar-ratio-max", worst, "%.2f");
values.number("fourbar-ratio-1", at1, "%.2f");
values.number("fourbar-ratio-geomean", std::exp(ratios / double(compared)), "%.2f");
values.text("fourbar-within-2", std::to_string(within2) + " of " + std::to_string(compared));
values.number("fourbar-plain-ratio-max", plain_worst, "%.1f");
std::printf("verified_dae: four-bar over 10 s: DAE route to t = %.2f in %.2f s of CPU (plain: t = %.2f, %.2f s), ODE route"
            " to t = %.2f in %.2f s; width of phi1 DAE/ODE: max %.2f, geometric mean %.2f, within 2x at %zu of %zu"
            " outputs (plain: max %.1f)\n", dae.t_reached, dae.cpu_seconds, plain.t_reached, plain.cpu_seconds,
            ode.t_reached, ode.cpu_seconds, worst, std::exp(ratios / double(compared)), within2, compared, plain_worst);
// <<Check the floating-point routes against the DAE route's enclosure>>
#line 3227 "lit/verifieddae.nw"
const auto check = [&](const char* key, const char* name, const auto& phi1_at, std::size_t n) {
    std::size_t inside = 0;
    double distance = 0.0;
    for (std::size_t k = 0; k < n && k < dae.outputs.size(); ++k) {
        const Interval& box = dae.outputs[k].state(0);
        const double p = phi1_at(k);
        inside += contains(box, p);
        distance = std::max(distance, std::max({box.lower() - p, p - box.upper(), 0.0}));
    }
    values.text(std::string("fourbar-") + key + "-inside", std::to_string(inside) + " of " + std::to_string(dae.outputs.size()));
    values.number(std::string("fourbar-") + key + "-distance", distance, "%.1e");
    std::printf("verified_dae: four-bar, %s inside at %zu of %zu outputs, largest distance %.2e\n", name, inside,
                dae.outputs.size(), distance);
};
check("ida", "IDAS", [&](std::size_t k) { return ida.x[k](0); }, ida.x.size());
check("adams", "CVODES Adams", [&](std::size_t k) { return adams.x[k](0); }, adams.x.size());
check("taylor", "Taylor DAE solver", [&](std::size_t k) { return taylor.value(k, 0); }, taylor.t.size());
double widest = 0.0;
for (const VerifiedDaeOutput& out : dae.outputs) widest = std::max(widest, width(out.state(0)));
values.number("fourbar-widest", widest, "%.1e");
#line 3157 "lit/verifieddae.nw"
}
// <<Run the spatial four-bar through the DAE route>>
#line 3257 "lit/verifieddae.nw"
void spatial_four_bar(verimob::book::BookValues& values, bool full) {
    const double t_end = full ? 2.0 : 0.5;
    VerifiedDaeOptions o;
    for (int k = 1; k <= int(std::lround(10 * t_end)); ++k) o.outputs.push_back(k * 0.1);
    const SpatialFourBarDaeModel model;
    MechanicalInitialSet x0{IVector::Zero(7), IVector::Zero(7), std::vector<bool>(7, false), std::vector<bool>(7, false)};
    x0.q_given[0] = x0.v_given[0] = true;                // beta and its rate; the six others determined
    x0.v(0) = Interval(0.5);
    const VerifiedDaeResult r = VerifiedDaeIntegrator<SpatialFourBarDaeModel>(model, o).integrate(x0, 0.0, t_end);
    std::printf("verified_dae: spatial four-bar: t = %.2f of %.2f in %.1f s of CPU: %s\n", r.t_reached, t_end,
                r.cpu_seconds, r.message.c_str());
    values.number("spatial-reached", r.t_reached, "%.2f");
    values.number("spatial-end", t_end, "%.1f");
    values.text("spatial-status", to_string(r.status));
    values.number("spatial-cpu", r.cpu_seconds, "%.1f");
    values.text("spatial-unique", r.initial.proved() ? "proved unique" : "not proved unique");
    
// <<Check the Taylor DAE solver against the spatial four-bar's enclosure>>
#line 3278 "lit/verifieddae.nw"
std::vector<double> times;
for (const VerifiedDaeOutput& out : r.outputs) times.push_back(out.t);
std::vector<std::vector<double>> jet(13);
for (int j = 0; j < 7; ++j) jet[std::size_t(j)] = {mid(r.initial(j, 0)), mid(r.initial(j, 1))};
DaetsSettings ds;
ds.tolerance = 1e-14;
const DaetsIntegrator<SpatialFourBarDaeModel> daets(model, analyse_structure(model).offsets, ds);
FixedComponents kept(13);                                // the multipliers: no entries
for (int j = 0; j < 7; ++j) kept[std::size_t(j)] = {j == 0, j == 0};   // beta and its rate kept, as in the verified run
const DaeTrajectory taylor = daets.integrate(0.0, PointJet<double>(jet), DaeOutput::at(times), InitialValues::Guess, kept);
std::ofstream table("spatial_four_bar.tex");
std::size_t inside = 0;
double distance = 0.0;
for (std::size_t k = 0; k < r.outputs.size() && k < taylor.t.size(); ++k) {
    const VerifiedDaeOutput& out = r.outputs[k];
    bool in = true;
    for (int j = 0; j < 14; ++j) {
        const double x = taylor.value(k, j % 7, j / 7);
        in = in && contains(out.state(j), x);
        distance = std::max(distance, std::max({out.state(j).lower() - x, x - out.state(j).upper(), 0.0}));
    }
    inside += in;
    char row[160];
    std::snprintf(row, sizeof row, "%.1f & %.12f & %.2e & %.2e & %.2e \\\\\n", out.t, mid(out.state(0)),
                  width(out.state(0)), max_width(out.state), max_width(out.lambda));
    table << row;
}
values.text("spatial-taylor-inside", std::to_string(inside) + " of " + std::to_string(r.outputs.size()));
values.number("spatial-taylor-distance", distance, "%.1e");
#line 3274 "lit/verifieddae.nw"
}
#line 2897 "lit/verifieddae.nw"
int main(int argc, char** argv) {
    const bool full = argc > 1 && std::string(argv[1]) == "--full";   // make bench-full: ten periods by Taylor models, twice
    verimob::book::BookValues values("verified_dae");
    pendulum_point(values);
    pendulum_set(values, full);
    four_bar(values);
    spatial_four_bar(values, full);
}
