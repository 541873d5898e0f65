// Numbers that several terms of a sum share, multiplied once.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "emit/language.hpp"

namespace idapbc {

/// `outputs` with the terms of every sum that have the same number c
/// (|c| != 1, rational) written as one term c*(...):
///   0.5*a*b - 0.5*c*d + x  ->  0.5*(a*b - c*d) + x
/// k multiplications by c become one. GiNaC distributes a number over a
/// sum as soon as the product is formed, so the term is a
/// detail::scaled_sum node, which the printer writes c*(...). Horner's form
/// never takes numbers out for that reason; run this after it (and after
/// share_reciprocals(), which looks for powers of sums by their exact form),
/// just before straight_line(). Deterministic: terms are grouped by the
/// value of their number, never by GiNaC's order, and the sum in c*(...)
/// has the sign the printer gives it (by its terms' text in `lang` with
/// `names`). The result equals the input; the rounding of the code differs
/// by the distributive law only.
std::vector<GiNaC::ex> take_out_numbers(const std::vector<GiNaC::ex>& outputs, Language lang,
                                        const NameTable& names);

}  // namespace idapbc
