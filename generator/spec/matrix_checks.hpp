// Load-time checks on the matrices of a spec (docs/mathematics.md §2, §4): each
// fails with an InputError at the offending entry, saying which entries.
#pragma once

#include <string_view>

#include "spec/numeric_probe.hpp"
#include "spec/spec.hpp"
#include "spec/value_reader.hpp"

namespace idapbc {

/// M = M^T, M_d = M_d^T, Kv = Kv^T: entries (i,j) and (j,i) are
/// same_expression. Fails at entry (j,i), j > i:
/// "M_d must be symmetric: entry (1,2) is 'a' but entry (2,1) is 'b'".
void check_symmetric(const Spec& spec, const ParsedMatrix& m, std::string_view name,
                     const NumericProbe& probe);

/// J2 = -J2^T: zero diagonal and (j,i) = -(i,j).
void check_skew(const Spec& spec, const ParsedMatrix& m, std::string_view name,
                const NumericProbe& probe);

/// rank G = m: the numeric rank (Eigen::FullPivLU, threshold 1e-10 relative)
/// of G at every point of `probe`, with nominal parameters.
void check_full_column_rank(const Spec& spec, const ParsedMatrix& G, const NumericProbe& probe);

/// Phi is affine in the accelerations: no q_ddot inside a function, and
/// every second derivative in the accelerations is zero (same_expression).
void check_affine_in_accelerations(const Spec& spec, const ParsedMatrix& Phi,
                                   const NumericProbe& probe);

}  // namespace idapbc
