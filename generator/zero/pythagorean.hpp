// sin(x)^2 + cos(x)^2 = 1, which GiNaC never applies by itself.
#pragma once

#include <ginac/ginac.h>

namespace idapbc {

/// Rewrites every even power of sin(x) through sin(x)^2 = 1 - cos(x)^2
/// (odd powers keep one sin(x) factor), so that polynomials in sin(x) and
/// cos(x) reach one normal form and sin(x)^2 + cos(x)^2 collapses to 1.
/// Without it, a G such as (-sin q3, cos q3) carries G^T G = sin^2 + cos^2
/// into every derived expression (PVTOL's control law grew 50-fold).
GiNaC::ex fold_sin_squares(const GiNaC::ex& e);

}  // namespace idapbc
