#include "spec/set_values.hpp"

#include <fmt/format.h>

#include "hardware_rules.hpp"  // runtime/: the rules the simulation applies

namespace idapbc {

const Constant* find_constant(const Spec& spec, std::string_view name) {
  for (const Constant* c : spec.prm_constants())
    if (c->name == name) return c;
  return nullptr;
}

std::vector<std::string> constant_names(const Spec& spec) {
  std::vector<std::string> names;
  for (const Constant* c : spec.prm_constants()) names.push_back(c->name);
  return names;
}

bool is_hardware_setting(std::string_view name) { return hardware::find_setting(name) != nullptr; }

std::vector<std::string> hardware_setting_names() {
  std::vector<std::string> names;
  for (const hardware::Setting& s : hardware::settings()) names.emplace_back(s.name);
  return names;
}

std::size_t hardware_setting_size(const Spec& spec, std::string_view name, const char** size_name) {
  const hardware::Setting& setting = *hardware::find_setting(name);
  if (size_name) *size_name = hardware::size_name(setting);
  return hardware::expected_size(setting, spec.n(), spec.inputs.size());
}

std::string hardware_values_problem(const Spec& spec, std::string_view name,
                                    const std::vector<double>& values) {
  return hardware::values_problem(*hardware::find_setting(name), values, spec.n(),
                                  spec.inputs.size());
}

std::string set_value_problem(const Constant& constant, double value, std::string_view source) {
  if (constant.positive && !(value > 0))
    return fmt::format("'{}' is declared positive, but {} gives it {}", constant.name, source, value);
  return {};
}

}  // namespace idapbc
