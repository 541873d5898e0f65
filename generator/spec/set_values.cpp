#include "spec/set_values.hpp"

#include <fmt/format.h>

namespace idapbc {

const Constant* find_constant(const Spec& spec, std::string_view name) {
  for (const auto* constants : {&spec.parameters, &spec.gains})
    for (const auto& c : *constants)
      if (c.name == name) return &c;
  return nullptr;
}

std::vector<std::string> constant_names(const Spec& spec) {
  std::vector<std::string> names;
  for (const auto* constants : {&spec.parameters, &spec.gains})
    for (const auto& c : *constants) names.push_back(c.name);
  return names;
}

std::string set_value_problem(const Constant& constant, double value, std::string_view source) {
  if (constant.positive && !(value > 0))
    return fmt::format("'{}' is declared positive, but {} gives it {}", constant.name, source, value);
  return {};
}

}  // namespace idapbc
