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

/// True when `name` is a hardware setting of the simulation (rate,
/// encoder_counts, encoder_range, noise, noise_seed, filter_cutoff,
/// delay_samples, u_max, du_max: runtime/hardware_rules.hpp).
bool is_hardware_setting(std::string_view name);

/// The names of the hardware settings, in the order the documentation lists them.
std::vector<std::string> hardware_setting_names();

/// How many values the hardware setting `name` takes in `spec` (1, n or m),
/// and "n", "m" or "" to say which.
std::size_t hardware_setting_size(const Spec& spec, std::string_view name, const char** size_name);

/// Why the hardware setting `name` cannot take `values` in `spec` (a wrong
/// count, or a value its rule refuses: "u_max must be > 0, got -1"), or ""
/// when it can. The one rule of a scenario's keys, --set and the runtime.
std::string hardware_values_problem(const Spec& spec, std::string_view name,
                                    const std::vector<double>& values);

/// Why `constant` cannot take `value`, or "" when it can: a constant declared
/// positive must stay > 0. `source` says who gave the value ("'set'", "--set").
std::string set_value_problem(const Constant& constant, double value, std::string_view source);

}  // namespace idapbc
