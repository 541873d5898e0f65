#include "cli/set_option.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "cli/option_text.hpp"
#include "spec/expression_parser.hpp"
#include "spec/set_values.hpp"
#include "spec/value_reader.hpp"
#include "user_error.hpp"

namespace idapbc::cli {

std::vector<std::string> checked_set_values(const Spec& spec,
                                            const std::vector<std::string>& assignments) {
  const SymbolTable no_symbols;  // a constant may use pi and nothing else
  std::vector<std::string> checked;
  for (const std::string& assignment : assignments) {
    const auto fail = [&](const std::string& message) {
      throw runtime::UserError(fmt::format("--set '{}': {}", assignment, message));
    };
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos) fail("expected NAME=VALUE");
    const std::string name = trim_blanks(assignment.substr(0, equals));
    const std::string values = assignment.substr(equals + 1);
    const Constant* constant = find_constant(spec, name);

    std::string normalized;
    std::vector<double> parsed;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = values.find(',', start);
      const std::string text = trim_blanks(values.substr(start, comma - start));
      double x = 0;
      try {
        x = constant_from_text(text, name, no_symbols);
      } catch (const ExpressionError& e) {
        fail(fmt::format("'{}' is not a number ({})", text, e.what()));
      } catch (const std::domain_error& e) {
        fail(fmt::format("'{}' is not a number ({})", text, e.what()));
      }
      if (constant)
        if (const std::string problem = set_value_problem(*constant, x, "--set"); !problem.empty())
          fail(problem);
      normalized += fmt::format("{}{}", normalized.empty() ? "" : ",", x);
      parsed.push_back(x);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    // A hardware setting obeys the rule of the same key in a scenario.
    if (!constant && is_hardware_setting(name))
      if (const std::string problem = hardware_values_problem(spec, name, parsed); !problem.empty())
        fail(problem);
    checked.push_back(name + "=" + normalized);
  }
  return checked;
}

}  // namespace idapbc::cli
