#include "spec/exact_number.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "spec/ascii.hpp"

namespace idapbc {

GiNaC::numeric exact_decimal(std::string_view literal) {
  const auto bad = [&] {
    return std::invalid_argument("'" + std::string(literal) + "' is not a decimal number");
  };
  std::size_t i = 0;
  std::string digits;  // the mantissa without its point
  long exponent = 0;   // value = digits * 10^exponent
  while (i < literal.size() && is_ascii_digit(literal[i])) digits += literal[i++];
  if (i < literal.size() && literal[i] == '.') {
    ++i;
    while (i < literal.size() && is_ascii_digit(literal[i])) {
      digits += literal[i++];
      --exponent;
    }
  }
  if (digits.empty()) throw bad();
  if (i < literal.size() && (literal[i] == 'e' || literal[i] == 'E')) {
    ++i;
    const bool negative = i < literal.size() && literal[i] == '-';
    if (i < literal.size() && (literal[i] == '-' || literal[i] == '+')) ++i;
    if (i == literal.size()) throw bad();
    long e = 0;
    for (; i < literal.size() && is_ascii_digit(literal[i]); ++i) {
      e = e * 10 + (literal[i] - '0');
      if (e > 1000)
        throw std::invalid_argument("the exponent of '" + std::string(literal) +
                                    "' is out of range");
    }
    exponent += negative ? -e : e;
  }
  if (i != literal.size()) throw bad();

  digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));
  const GiNaC::numeric mantissa(digits.c_str());
  const GiNaC::numeric ten_power = GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(std::labs(exponent)));
  return exponent >= 0 ? mantissa * ten_power : mantissa / ten_power;
}

GiNaC::numeric exact_double(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("number is not finite");
  const std::string text = fmt::format("{}", std::fabs(x));
  const GiNaC::numeric magnitude = exact_decimal(text);
  return x < 0 ? -magnitude : magnitude;
}

}  // namespace idapbc
