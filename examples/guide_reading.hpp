// Tangled from lit/guide.nw by notangle; do not edit: edit lit/guide.nw and run make tangle.
#line 507 "lit/guide.nw"
// examples/guide_reading.hpp — how the guide's examples read and write a verified run (lit/guide.nw).
#pragma once
#include <cstdio>
#include <fstream>
#include <string>
#include "verimob/ivp.hpp"
#include "support/book_values.hpp"

namespace verimob::guide {
// <<Read how far a verified run came>>
#line 421 "lit/guide.nw"
inline void report(verimob::book::BookValues& values, const std::string& key, const IvpResult& r) {
    if (r.completed())
        std::printf("%s: completed, verified on [0, %g] in %zu steps, %.3f s CPU\n", key.c_str(), r.t_reached,
                    r.steps.size(), r.cpu_seconds);
    else
        std::printf("%s: stopped at t = %.4f: %s (%s), %zu steps, %.3f s CPU\n", key.c_str(), r.t_reached,
                    to_string(r.status), r.message.c_str(), r.steps.size(), r.cpu_seconds);
    values.number(std::string(key) + "-t", r.t_reached, "%.3f");
    values.text(std::string(key) + "-status", to_string(r.status));
    values.number(std::string(key) + "-steps", double(r.steps.size()), "%.0f");
    values.number(std::string(key) + "-cpu", r.cpu_seconds, "%.2f");
}
// <<Write the widths of the angle's enclosure>>
#line 439 "lit/guide.nw"
inline void write_angle_widths(const verimob::IvpResult& r, const std::string& path) {
    std::ofstream out(path);
    out << "t,width\n";
    out.precision(6);
    for (const verimob::IvpStep& step : r.steps)
        out << step.t1 << ',' << verimob::width(step.enclosure(1)) << '\n';
}
// <<Keep a verified run: its CSV file, its widths and its figures>>
#line 453 "lit/guide.nw"
inline void keep(verimob::book::BookValues& values, const std::string& key, const IvpResult& r,
                 const std::string& csv, const std::string& widths_csv) {
    r.write_csv(csv);
    write_angle_widths(r, widths_csv);
    report(values, key, r);
}
#line 519 "lit/guide.nw"
}  // namespace verimob::guide
