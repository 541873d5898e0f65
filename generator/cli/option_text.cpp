#include "cli/option_text.hpp"

#include <stdexcept>

#include "spec/exact_number.hpp"

namespace idapbc::cli {

std::string trim_blanks(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

const CLI::Validator& decimal_validator() {
  static const CLI::Validator decimal(
      [](std::string& text) -> std::string {
        try {
          exact_decimal(text);
          return {};
        } catch (const std::invalid_argument&) {
          return "'" + text + "' is not a decimal number";
        }
      },
      "DECIMAL");
  return decimal;
}

}  // namespace idapbc::cli
