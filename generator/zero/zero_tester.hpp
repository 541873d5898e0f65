// The zero test (docs/mathematics.md §11.1): a residual counts as zero when
// it simplifies to 0 symbolically or, where simplification is inconclusive,
// when it is below a relative tolerance at many seeded random points of the
// declared domain, evaluated at high precision. The verdict says which
// method decided and, for a nonzero residual, where it is not zero.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "zero/positivity.hpp"
#include "zero/sampling.hpp"
#include "zero/simplify_radicals.hpp"

namespace idapbc {

/// How the numeric certificate samples and judges a residual.
struct ZeroOptions {
  int points = 24;                ///< points at which the residual must vanish
  int digits = 50;                ///< significant digits of every evaluation
  double tolerance = 1e-40;       ///< largest relative residual that counts as zero
  std::uint64_t seed = 0x1da9bc;  ///< seed of the point sequence
  /// Residuals of more nodes than this skip the symbolic attempt (which can
  /// grow without bound) and go to the certificate at once.
  std::size_t symbolic_budget = 4000;
};

/// Symbols whose values follow from the others at a point (the entries of
/// M^-1 in the structured derivation): `complete` adds them to a point that
/// has every boxed symbol, or returns false where they are undefined.
struct DependentSymbols {
  std::vector<GiNaC::ex> symbols;
  std::function<bool(GiNaC::exmap&)> complete;
};

/// Which method decided a verdict.
enum class ZeroMethod { Symbolic, Numeric };

/// The outcome of one zero test.
struct ZeroVerdict {
  bool is_zero = false;
  ZeroMethod method = ZeroMethod::Symbolic;  ///< which method decided
  GiNaC::ex simplified;                      ///< the residual after simplify_radicals
  int points = 0;                    ///< points evaluated by the certificate (0 if symbolic)
  int digits = 0;                    ///< digits of those evaluations (0 if symbolic)
  double max_relative_residual = 0;  ///< over those points
  /// When the certificate found a nonzero value: the residual's free
  /// symbols (in box order) and their coordinates there.
  std::vector<std::pair<GiNaC::ex, double>> counterexample;
  double counterexample_value = 0;  ///< the residual's value there (not relative)
  /// Set when the certificate could not decide because the residual could
  /// not be evaluated at enough points; the verdict is then "not zero".
  std::string note;
  /// The residual was over ZeroOptions::symbolic_budget nodes: no symbolic attempt.
  bool over_budget = false;
};

/// Decides whether residuals vanish identically on a box of the domain.
class ZeroTester {
 public:
  /// `boxes`: the open interval of every free symbol a residual may contain.
  /// Throws std::invalid_argument for a box that is not a finite interval
  /// lo < hi of a symbol, for two boxes of one symbol, and for options out
  /// of range (points < 1, digits < 1, tolerance < 0).
  explicit ZeroTester(std::vector<SampleBox> boxes, ZeroOptions options = {},
                      DependentSymbols dependent = {});

  /// Simplifies the residual (simplify_radicals); 0 is a symbolic verdict.
  /// Otherwise evaluates the residual as given at `points` points drawn by
  /// PointSampler(boxes, seed), substituting exact rational coordinates
  /// and evaluating at `digits` digits (GiNaC::Digits is restored after).
  /// The relative residual at a point is |r| / magnitude(r) (magnitude.hpp;
  /// 0 when r is exactly 0). The residual is zero when that stays within
  /// `tolerance` at every point; the first point beyond it is the
  /// counterexample. Points where the residual is undefined or complex are
  /// redrawn, up to 4 draws per point wanted; when that is not enough the
  /// verdict is "not zero" with a note. A residual without free symbols is
  /// evaluated once. Throws std::invalid_argument when the residual has a
  /// free symbol without a box.
  ZeroVerdict test(const GiNaC::ex& residual) const;

 private:
  ZeroVerdict certify(const GiNaC::ex& residual, ZeroVerdict verdict) const;

  std::vector<SampleBox> boxes_;
  ZeroOptions options_;
  DependentSymbols dependent_;
};

/// The method that decided: "symbolic" or
/// "numeric certificate (24 points, 50 digits)".
std::string describe(const ZeroVerdict& verdict);

/// One line for a report, e.g.
///   "zero (symbolic)"
///   "zero (numeric certificate (24 points, 50 digits), max relative residual 3.2e-51)"
///   "not zero: -q1+sqrt(q1^2) = 0.75 at q1 = -0.375 (numeric certificate (2 points, 50 digits))"
///   "not decided: sqrt(-1-q1^2): <note>"
std::string explain(const ZeroVerdict& verdict);

}  // namespace idapbc
