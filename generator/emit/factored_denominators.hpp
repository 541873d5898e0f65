// Quotients over a power of a sum rewritten in powers of that sum, so that
// the code keeps the denominator factored instead of expanding it into the
// numerator.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "emit/language.hpp"

namespace idapbc {

/// `outputs` with every product N*D^e (N and D sums, e < 0) whose numerator
/// can be written in powers of D rewritten as the sum of those powers:
///   N = c0 + c1*D + c2*D^2 + ...   (D-adic expansion: repeated polynomial
///                                   division by D in one of its variables)
///   N*D^e = c0*D^e + c1*D^(e+1) + c2*D^(e+2) + ...
/// with the powers of D inside the c_i (sqrt(D), say) merged into the
/// exponents, so that D^2*sqrt(D)/(D*sqrt(D)) is D, not an expanded
/// polynomial over D^(3/2). The symbolic core hands over each law as one
/// expanded fraction (the ball and beam's u_es is a degree-4 polynomial in
/// q1 over (L^2 + q1^2)^(3/2)); written in powers of D, it is the few terms
/// a hand derivation keeps, and the powers of D are shared temps.
///
/// Used only where it makes the code smaller: a rewritten product is kept
/// when its operations, counted over its distinct subexpressions after the
/// Horner form (what the CSE computes once), are fewer than before; among
/// D's variables the division runs in, the one with the fewest operations
/// wins, ties to the first in GiNaC's canonical order of the printed text.
/// The result equals the input (an exact polynomial identity, checked by
/// expansion for every rewrite) and is deterministic.
std::vector<GiNaC::ex> factor_denominators(const std::vector<GiNaC::ex>& outputs, Language lang,
                                           const NameTable& names);

/// The operations the CSE'd code of `e` needs, roughly: each distinct
/// sub-expression counted once, an n-ary sum or product as n - 1 operations,
/// an integer power by repeated squaring, a division or a call as one.
long count_operations(const std::vector<GiNaC::ex>& expressions);

}  // namespace idapbc
