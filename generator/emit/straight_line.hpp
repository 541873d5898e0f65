// Straight-line code with common-subexpression elimination (CSE).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "emit/language.hpp"

namespace idapbc {

/// The body of one function: temporaries, then one expression per output.
struct StraightLine {
  /// (name, expression) in evaluation order, e.g. ("t0", "q[0]*q[0]"); the
  /// caller declares them as `const double t0 = q[0]*q[0];`.
  std::vector<std::pair<std::string, std::string>> temps;
  /// One expression per input expression, reading the temps.
  std::vector<std::string> outputs;
};

/// Options of straight_line().
struct CseOptions {
  bool enabled = true;        ///< false: no temps, outputs as print_expression()
  std::string prefix = "t";   ///< temps are named prefix0, prefix1, ...
  /// When > 0: an expression printed longer than this is cut, its longest
  /// operand becoming a temp, until it fits (or has nothing left to cut).
  std::size_t max_expression_length = 0;
};

/// Straight-line code for several outputs of one function, with common
/// subexpressions computed once into temps.
///
/// What is shared: every sub-expression that appears in the printed code (see
/// emit/code_printer.hpp for the exact list) and is used more than once,
/// anywhere in any output, compared structurally. This includes
///  - any repeated sum, function call or power: (L^2 + q1^2) under several
///    powers, sin(q2) in several outputs;
///  - square roots across half-integer powers: x^(1/2), x^(3/2), x^(-1/2)
///    and x^(-3/2) all use one std::sqrt(x);
///  - x^-n and x^n, since x^-n prints as 1.0/x^n;
///  - divisions by one denominator D in several places: they multiply by a
///    temp holding 1.0/D instead (a*t, b*t), so D is divided into once;
///  - whole numerators and denominators: a*b in 2*a*b and a*b/c, c*d in
///    x/(c*d) and y/(c*d);
///  - x and -x, and x and 2*x (a sign or constant factor is applied to the
///    shared code, it never makes a temp of its own);
///  - smaller integer powers inside larger ones: x^4 is x^2*x^2, x^3 is
///    x^2*x, x^7 is x^6*x with x^6 = x^3*x^3 (no pow() up to x^16).
/// What is not: a common factor of two different products (a*b in a*b*c and
/// a*b*d) or a common part of two different sums, because GiNaC's products
/// and sums are n-ary; symbols and numbers (nothing to save).
///
/// Calls of the math library (sin, asinh, ...) always get a temp, and they
/// and the temps their arguments need come first: a call clobbers every
/// floating-point register, so values live across it are spilled.
/// Otherwise temps are numbered in order of first evaluation; every temp is
/// defined before its first use (by outputs or other temps). Deterministic: the same
/// expressions give the same text. Throws CodegenError as print_expression(),
/// when `options.prefix` is not a valid identifier, or when a temp name would
/// shadow a name used in `names`.
StraightLine straight_line(const std::vector<GiNaC::ex>& outputs, Language lang,
                           const NameTable& names, const CseOptions& options = {});

}  // namespace idapbc
