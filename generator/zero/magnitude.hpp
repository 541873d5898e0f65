// The scale against which the numeric certificate measures a residual.
#pragma once

#include <ginac/ginac.h>

namespace idapbc {

/// The size e would have at `point` if none of its terms cancelled:
/// |c| for a number, |value| for a symbol, the sum of the terms'
/// magnitudes for a sum, the product of the factors' magnitudes for a
/// product, magnitude(base)^exponent for a power with a numeric exponent,
/// and |value| for anything else (function calls, symbolic exponents).
/// Computed in floating point at the current GiNaC::Digits. Evaluation
/// errors propagate (GiNaC::pole_error, std::domain_error, ...).
GiNaC::numeric magnitude(const GiNaC::ex& e, const GiNaC::exmap& point);

}  // namespace idapbc
