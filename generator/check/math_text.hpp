// Expressions and matrices as report text, deterministically.
//
// GiNaC's own printer orders sums and products by hash values that change from
// one run to the next (they include addresses), so a report printed with it
// would differ between runs. The report prints through the code printer's
// Math language instead, which orders operands by their text.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "spec/spec.hpp"

namespace idapbc {

/// `e` as plain text: x^2, sqrt(L^2 + q1^2), exact constants kept (1/2, sqrt(2)).
std::string math_text(const GiNaC::ex& e);

/// The shortest (as math_text) of a few equal forms of `e`: as is, with common
/// factors collected (L^2 sqrt(b) + q1^2 sqrt(b) -> b^(3/2) for b = L^2 + q1^2),
/// as one fraction with collected numerator and denominator, factored.
GiNaC::ex readable(const GiNaC::ex& e);

/// `e` with the value of each definition replaced by its name (in file
/// order, each value folded by those above it), where the value occurs
/// as a subexpression (a product or power of it included: r2^(3/2) for
/// (L^2 + q1^2)^(3/2)). A definition that is a number is left alone. For
/// display only: the names are symbols no later stage knows.
GiNaC::ex fold_definitions(const GiNaC::ex& e, const std::vector<Definition>& definitions);

/// readable(), measured and returned with the definitions folded in: the
/// shortest of its forms once the names stand for their values.
GiNaC::ex readable(const GiNaC::ex& e, const std::vector<Definition>& definitions);

/// `a` as [a11, a12; a21, a22], each entry through math_text().
std::string math_text(const GiNaC::matrix& a);

}  // namespace idapbc
