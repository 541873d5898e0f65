// Limits on what a spec may ask for, so that no input can overflow the stack
// in GiNaC's recursive parser or make the symbolic checks run out of time or
// memory. Each is documented in docs/spec-format.md ("Limits"); the shipped
// systems stay far below every one.
#pragma once

#include <cstddef>

namespace idapbc::limits {

/// The spec file (1 MiB; the shipped specs are under 12 KiB).
constexpr std::size_t kSpecBytes = 1 << 20;
/// One expression string (64 KiB).
constexpr std::size_t kExpressionBytes = 64 << 10;
/// Nesting of parentheses, function calls included: GiNaC's parser recurses
/// once per level and overflows the stack at a few thousand.
constexpr int kNestingDepth = 100;
/// The magnitude of a constant exponent: q1^100 and (a + b)^(-3/2) are fine,
/// q1^10000000000 is not.
constexpr double kExponent = 100;
/// The polynomial degree the expression reaches if expanded, estimated from
/// its tree ((q1^10)^20 has degree 200).
constexpr double kDegree = 200;
/// The number of terms the expression has if expanded, estimated from its
/// tree: (q1 + q2 + L + g)^60 has C(63, 3) = 39711.
constexpr double kExpandedTerms = 5000;
/// The decimal digits of a constant (2^100^... grows them exponentially).
constexpr double kConstantDigits = 10000;
/// Nesting of exponentials: exp, sinh, cosh and a power with a non-constant
/// exponent (x^y). exp(exp(q1)) overflows any float for q1 > 7, exp(exp(exp(q1)))
/// makes the high-precision numeric checks allocate without bound.
constexpr int kExponentialNesting = 2;
/// The nodes of an expression's tree with its [definitions] written out: a
/// chain of definitions each using the one before twice doubles the size per
/// line; the largest expression a 64 KiB string can hold has fewer.
constexpr double kWrittenOutNodes = 1 << 16;

}  // namespace idapbc::limits
