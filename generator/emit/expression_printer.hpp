// One GiNaC expression as C++ or C99 code.
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "emit/language.hpp"

namespace idapbc {

/// Prints `e` as an expression of type double in `lang`: C++ calls std::sqrt,
/// std::sin, ...; C99 calls the <math.h> functions (sqrt, sin, ..., fabs).
/// Symbols print as their `names` entry. Rules:
///  - exact constants fold to one correctly rounded literal (1/3, sqrt(2), pi,
///    sqrt(2)*pi: evaluated at 50 digits), see fold_constant();
///  - x^2..x^4 print as x*x..., x^n (n >= 5) as std::pow(x, n), x^(1/2) as
///    std::sqrt(x), x^(k+1/2) as x^k*std::sqrt(x), x^(1/3) as std::cbrt(x),
///    other exponents as std::pow(x, e);
///  - products with negative powers print as one fraction a*b/(c*d), and
///    x^-e as 1.0/x^e;
///  - negative terms print as subtraction (a - b, -a*b);
///  - operands of sums and products appear in the order of their text, so the
///    output does not depend on GiNaC's hash-based internal order.
/// Throws CodegenError naming the node for anything else: symbols missing from
/// `names`, functions without a <cmath> counterpart, derivatives of functions,
/// complex numbers, non-expressions (relations, matrices, lists...).
std::string print_expression(const GiNaC::ex& e, Language lang, const NameTable& names);

}  // namespace idapbc
