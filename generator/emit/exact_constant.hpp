// Folding exact constants (1/3, sqrt(2), pi, sqrt(2)*pi, ...) to doubles.
#pragma once

#include <ginac/ginac.h>

namespace idapbc {

/// True when `e` contains no symbol: a number, a GiNaC constant (Pi, ...), or
/// sums, products, powers and function calls of those.
bool is_exact_constant(const GiNaC::ex& e);

/// The value of the exact constant `e` as the double nearest to it: exact
/// rationals convert directly, everything else is evaluated by GiNaC at 50
/// significant digits first, so the result is correctly rounded for all
/// practical purposes. Throws CodegenError when `e` does not evaluate to a
/// number, is not real, overflows a double or underflows to zero.
double fold_constant(const GiNaC::ex& e);

}  // namespace idapbc
