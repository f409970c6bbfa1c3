// Tangled from lit/sundials.nw by notangle; do not edit: edit lit/sundials.nw and run make tangle.
#line 459 "lit/sundials.nw"
// verimob/sensitivity_request.hpp — a sensitivity asked for by name: to a parameter or to an initial value.
#pragma once
#include <string>
#include <utility>

namespace verimob {
// <<Define the sensitivity request>>
#line 471 "lit/sundials.nw"
struct SensitivityOf {
    enum class Kind { Parameter, InitialValue };
    Kind kind;
    std::string name;
    std::string label() const { return kind == Kind::Parameter ? name : name + "_0"; }
};
inline SensitivityOf wrt_parameter(std::string name) {
    return {SensitivityOf::Kind::Parameter, std::move(name)};
}
inline SensitivityOf wrt_initial_value(std::string state) {
    return {SensitivityOf::Kind::InitialValue, std::move(state)};
}
#line 466 "lit/sundials.nw"
}  // namespace verimob
