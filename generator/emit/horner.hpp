// Nested (Horner) form of expanded sums, so the code does fewer operations.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "emit/language.hpp"

namespace idapbc {

/// `outputs` with every sum of products rewritten in nested form, greedily:
/// the factor shared by the most terms of a sum is taken out,
///   a*b*x + a*c + d  ->  a*(b*x + c) + d,
/// and the same is done inside both parts, recursively; integer powers count
/// as repeated factors (x^3*y + x*z -> x*(x^2*y + z)). The symbolic core hands
/// code generation expanded normal forms (24 products over one denominator
/// for the ball and beam's u0); nesting them halves the multiplications, and
/// sums that reappear inside (L^2 + q1^2 from L^2*sqrt(D) + q1^2*sqrt(D))
/// become shared subexpressions for straight_line().
///
/// The result is mathematically equal to the input (only the distributive
/// law is used, never division by an expression), prints through the same
/// printer and is deterministic: ties between factors are broken by their
/// printed text in `lang` with `names`, never by GiNaC's internal order.
/// Numbers are never taken out (GiNaC would distribute them back); exact
/// constants such as sqrt(2) are.
std::vector<GiNaC::ex> horner_form(const std::vector<GiNaC::ex>& outputs, Language lang,
                                   const NameTable& names);

}  // namespace idapbc
