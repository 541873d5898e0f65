// Part of simplify_radicals: puts every radical into the form
//   f1^r1 * f2^r2 * ... * rest^r
// where the f_i are provably positive irreducible factors of its base, so
// that equal radicals written differently (sqrt(L^2/(L^2+q1^2)) and
// L/sqrt(L^2+q1^2)) end up with the same bases.
#pragma once

#include <ginac/ginac.h>

namespace idapbc {

/// True when e is a radical: b^r with r a non-integer rational number.
bool is_radical(const GiNaC::ex& e);

/// e with each power b^r (r a non-integer rational) rewritten as follows:
/// b is brought to lowest terms N/D (normal()), N and D are factored, and
/// the exponent is distributed over every factor f that is provably
/// positive (or whose negative is): (f^k * X)^r = f^(k*r) * X^r holds for
/// f > 0 and any X. Positive rational constants are split into primes
/// (sqrt(12) = 2*sqrt(3)). Factors not provably positive stay together in
/// one base X, so sqrt(q1^2) is left alone for a real q1. Bases that
/// themselves contain radicals are kept whole. The result equals e wherever
/// e is defined.
GiNaC::ex split_radical_bases(const GiNaC::ex& e);

}  // namespace idapbc
