// Every negative power of a base from one reciprocal of it.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "emit/language.hpp"

namespace idapbc {

/// `outputs` with the negative powers of every sum that appears under two
/// or more different negative exponents (D^-1, D^(-1/2) and D^(-3/2), say)
/// written through one reciprocal r = 1.0/D: D^-2 = r*r,
/// D^(-1/2) = sqrt(D)*r, D^(-3/2) = D^(-1/2)*r (detail::reciprocal_power
/// nodes, which the printer and the CSE know). One division instead of one
/// per exponent: a division takes several times a multiplication's latency
/// and does not pipeline. A base with a single negative exponent keeps its
/// division (x/D, or the CSE's shared 1.0/D). Integer and half-integer
/// exponents only; symbols and constants are left alone (a/(b*c) is one
/// division already).
///
/// Under an integer exponent a sum is taken with the sign the printer gives
/// it (CodePrinter::canonical_sum, by the printed text of its terms in `lang`
/// with `names`), the -1 of an odd power going into the product: GiNaC hands
/// (x - y)^-1 over as it is or as -(y - x)^-1, from run to run (its order of
/// terms follows hash values that follow the addresses at which the shared
/// libraries load), and a reciprocal node keeps the sum exactly as written.
/// A sum under a half-integer exponent keeps its form: the mathematics
/// fixes its sign.
std::vector<GiNaC::ex> share_reciprocals(const std::vector<GiNaC::ex>& outputs, Language lang,
                                         const NameTable& names);

}  // namespace idapbc
