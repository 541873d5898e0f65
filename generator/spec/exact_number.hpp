// Numbers in a spec are read exactly: "0.1" is 1/10, not the double nearest
// to it, so that the symbolic checks see the values the user wrote.
#pragma once

#include <ginac/ginac.h>

#include <string_view>

namespace idapbc {

/// The exact rational value of a decimal literal: digits, an optional
/// fraction and an optional exponent ("12", "0.25", "3.", ".5", "1e-3",
/// "6.02E+23"). Throws std::invalid_argument on anything else or on an
/// exponent beyond +-1000.
GiNaC::numeric exact_decimal(std::string_view literal);

/// The exact rational value of the shortest decimal that reads back as `x`
/// (0.1 -> 1/10). Throws std::invalid_argument when `x` is not finite.
GiNaC::numeric exact_double(double x);

}  // namespace idapbc
