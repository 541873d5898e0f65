// The values a scenario may give the declared parameters and gains, whether
// the spec's `set = { ... }` or `idapbc simulate --set` gives them: one rule
// for both, so that the command line accepts exactly what a spec would.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "spec/spec.hpp"

namespace idapbc {

/// The declared parameter or gain called `name`, or nullptr.
const Constant* find_constant(const Spec& spec, std::string_view name);

/// The names of the declared parameters and gains, in declaration order.
std::vector<std::string> constant_names(const Spec& spec);

/// Why `constant` cannot take `value`, or "" when it can: a constant declared
/// positive must stay > 0. `source` says who gave the value ("'set'", "--set").
std::string set_value_problem(const Constant& constant, double value, std::string_view source);

}  // namespace idapbc
