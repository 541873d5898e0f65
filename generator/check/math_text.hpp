// Expressions and matrices as report text, deterministically.
//
// GiNaC's own printer orders sums and products by hash values that change from
// one run to the next (they include addresses), so a report printed with it
// would differ between runs. The report prints through the code printer's
// Math language instead, which orders operands by their text.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace idapbc {

/// `e` as plain text: x^2, sqrt(L^2 + q1^2), exact constants kept (1/2, sqrt(2)).
std::string math_text(const GiNaC::ex& e);

/// The shortest (as math_text) of a few equal forms of `e`: as is, with common
/// factors collected (L^2 sqrt(b) + q1^2 sqrt(b) -> b^(3/2) for b = L^2 + q1^2),
/// as one fraction with collected numerator and denominator, factored.
GiNaC::ex readable(const GiNaC::ex& e);

/// `a` as [a11, a12; a21, a22], each entry through math_text().
std::string math_text(const GiNaC::matrix& a);

}  // namespace idapbc
