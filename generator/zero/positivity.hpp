// Sign facts that can be read off an expression's structure, without
// evaluating it. Every rule is sufficient, none is necessary: `false` means
// "not provable by these rules", never "negative". The radical simplifier
// relies on them to split (a*b)^r = a^r * b^r, which holds only for a > 0.
#pragma once

#include <ginac/ginac.h>

namespace idapbc {

/// True when e is real wherever it is defined, for all real values of its
/// real symbols. Rules: real numbers; symbols GiNaC knows to be real
/// (realsymbol, possymbol); the constants Pi, Euler, Catalan; sums and
/// products of real expressions; integer powers of real expressions and real
/// powers of provably nonnegative ones; sin, cos, tan, sinh, cosh, tanh, exp,
/// atan and asinh of a real argument; log of a provably positive argument;
/// abs of anything.
bool is_provably_real(const GiNaC::ex& e);

/// True when e >= 0 wherever it is defined. Rules: provably positive
/// expressions; zero; sums and products of nonnegative expressions; even
/// integer powers of real expressions; real powers of nonnegative ones;
/// abs of anything.
bool is_provably_nonnegative(const GiNaC::ex& e);

/// True when e > 0 wherever it is defined. Rules: whatever GiNaC itself knows
/// to be positive (positive numbers, possymbols, Pi, ...); sums whose terms
/// are all nonnegative with at least one positive (so L^2 + q1^2 with L a
/// possymbol and q1 a realsymbol, or 1 + sin(q2)^2); products of positive
/// factors; real powers of positive bases (sqrt(L^2 + q1^2),
/// (L^2 + q1^2)^(-3/2)); exp and cosh of a real argument.
/// Not positive: q1^2 (zero at q1 = 0), sqrt(q1^2), L - q1.
bool is_provably_positive(const GiNaC::ex& e);

}  // namespace idapbc
