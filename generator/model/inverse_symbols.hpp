// The inverse of a symmetric matrix kept as symbols (the structured
// derivation, docs/codegen.md): instead of building A^-1 symbolically, whose
// entries grow like n! and whose derivatives grow faster, every entry of A^-1
// is an opaque symbol. Derivatives follow d(A^-1)/dq_i = -A^-1 (dA/dq_i) A^-1;
// numbers come from a numeric inverse of A at the point (50 digits in the
// zero test, a fixed-size Cholesky factorization in the generated code).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "model/calculus.hpp"

namespace idapbc {

class InverseSymbols {
 public:
  /// Symbols for the inverse of the symmetric `a` (n x n), named
  /// `<base>_<i>_<j>` (1-based, i <= j), e.g. Minv_1_2. `q` are the
  /// coordinates a depends on.
  InverseSymbols(const GiNaC::matrix& a, const std::string& base, const Symbols& q);

  /// A, whose inverse the symbols stand for.
  const GiNaC::matrix& of() const { return of_; }
  /// A^-1 as a symmetric matrix of symbols.
  const GiNaC::matrix& inverse() const { return inverse_; }
  /// The n(n+1)/2 distinct symbols, upper triangle by rows.
  const Symbols& symbols() const { return symbols_; }
  /// Row and column (0-based, i <= j) of symbols()[s].
  std::pair<unsigned, unsigned> position(std::size_t s) const { return positions_[s]; }
  /// d(A^-1)/dq_i = -A^-1 (dA/dq_i) A^-1, in the symbols.
  const GiNaC::matrix& derivative(std::size_t i) const { return derivative_[i]; }

  /// Adds the value of every symbol at `point` (which must give numbers for
  /// A's entries) by a numeric inverse at the current GiNaC::Digits. Returns
  /// false, adding nothing, where A is singular or not a real number there.
  bool complete(GiNaC::exmap& point) const;

 private:
  GiNaC::matrix of_, inverse_;
  Symbols symbols_;
  std::vector<std::pair<unsigned, unsigned>> positions_;
  std::vector<GiNaC::matrix> derivative_;
};

}  // namespace idapbc
