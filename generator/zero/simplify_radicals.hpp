// Positivity-aware simplification: the symbolic half of the zero test.
#pragma once

#include <ginac/ginac.h>

namespace idapbc {

/// Simplifies radicals and rational functions using the signs the symbols
/// declare. Steps: even powers of sines become cosines (fold_sin_squares);
/// function calls become atoms (their arguments simplified
/// the same way); radicals are split over provably positive factors of
/// their bases (split_radical_bases); each radical base b becomes a symbol
/// s_b = b^(1/D) (RadicalSymbols); normal() brings the rational function to
/// lowest terms; its numerator and denominator are reduced modulo
/// s_b^D = b. A zero numerator returns 0; otherwise the reduced fraction is
/// returned with the radicals and calls put back.
///
/// Recognized, e.g. (L a possymbol, q1 a realsymbol):
///   sqrt(L^2/(L^2+q1^2)) - L/sqrt(L^2+q1^2),
///   diff(asinh(q1/L), q1) - 1/sqrt(L^2+q1^2),
///   (sqrt(L^2+q1^2) + q1)*(sqrt(L^2+q1^2) - q1) - L^2.
/// Never simplified: sqrt(q1^2) - q1 (it is 2|q1| for q1 < 0).
///
/// The result equals e wherever e is defined. When GiNaC cannot carry a
/// step out (normal() on some non-rational coefficients, say), e is
/// returned unchanged.
GiNaC::ex simplify_radicals(const GiNaC::ex& e);

}  // namespace idapbc
