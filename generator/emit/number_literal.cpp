#include "emit/number_literal.hpp"

#include <fmt/format.h>

#include <cmath>

#include "emit/codegen_error.hpp"

namespace idapbc {

std::string format_double(double x) {
  if (!std::isfinite(x)) throw CodegenError(fmt::format("cannot print the non-finite double {}", x));
  // fmt's default presentation is the shortest text that round-trips and
  // ignores the locale; it only lacks the ".0" that makes "2" a double.
  std::string text = fmt::format("{}", x);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string format_float(float x) {
  if (!std::isfinite(x)) throw CodegenError(fmt::format("cannot print the non-finite float {}", x));
  // fmt prints a float in the shortest text that round-trips as a float.
  std::string text = fmt::format("{}", x);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text + "f";
}

}  // namespace idapbc
