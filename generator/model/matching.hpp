// The matching PDEs of IDA-PBC (docs/mathematics.md §5, §6) and the solver that
// finds J2 from the kinetic one.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "model/symbolic_model.hpp"

namespace idapbc {

/// Rows of G_perp { grad_q(p^T M^-1 p) - M_d M^-1 grad_q(p^T M_d^-1 p) + 2 J2 M_d^-1 p }:
/// a column of n - m quadratic forms in p that must vanish identically.
GiNaC::matrix kinetic_residual(const SymbolicModel& model, const GiNaC::matrix& J2);

/// Rows of G_perp { grad_q V - M_d M^-1 grad_q V_d }: n - m functions of q.
GiNaC::matrix potential_residual(const SymbolicModel& model);

/// J2 solved from the kinetic PDE with every entry linear in p:
/// J2_ij = alpha_ij(q)^T p for i < j, J2_ji = -J2_ij.
struct J2Solution {
  bool consistent = false;
  GiNaC::matrix J2;                       ///< n x n, skew (the pivot solution when inconsistent)
  std::vector<std::string> free_unknowns; ///< unknowns left free and set to zero
  std::size_t equations = 0, unknowns = 0, rank = 0;
  /// When inconsistent: the equation that fails, where it comes from, and the verdict.
  std::string failing_equation;
  GiNaC::ex failing_residual;
  ZeroVerdict failing_verdict{};

  /// Records the equation `where` whose residual's verdict is not zero.
  void fail(std::string where, const ZeroVerdict& verdict) {
    consistent = false;
    failing_equation = std::move(where);
    failing_residual = verdict.simplified;
    failing_verdict = verdict;
  }
};

/// Solves the linear system for the alpha's: a numeric rank decision picks the
/// pivot unknowns and equations, the pivot block is solved symbolically, and
/// every equation is then re-checked with the zero tester (the non-pivot ones
/// are the consistency conditions). `tester` samples q and the parameters.
J2Solution solve_J2(const SymbolicModel& model, const ZeroTester& tester);

/// The structured derivation's solver (model.structured; solve_J2 calls it):
/// with z = M_d^-1 p and J2_ij = beta_ij(q)^T z, the kinetic PDE reads
///   z^T Q_r z + 2 (G_perp J2(z) z)_r = 0 for every z, row r, where
///   Q_r = -sum_i (G_perp)_ri N^T (dM/dq_i) N + sum_i (G_perp M_d M^-1)_ri dM_d/dq_i,
///   N = M^-1 M_d,
/// so the coefficient matrix of the unknowns beta holds entries of G_perp
/// only, and M^-1 never has to be solved for symbolically. Pivots are chosen
/// by exact elimination (numbers first, then entries free of q, then the
/// entry farthest from zero over a fixed grid of the domain), never at one
/// sample point; free unknowns are set to zero.
J2Solution solve_J2_structured(const SymbolicModel& model, const ZeroTester& tester);

}  // namespace idapbc
