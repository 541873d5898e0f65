#include "model/matching.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <sstream>

#include "zero/expression_size.hpp"

namespace idapbc {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

/// simplify_radicals(e) while e is small enough for it (as j2_structured and
/// control_laws do); the zero tester decides the rest.
ex simplified_within_budget(const ex& e) {
  return within_budget(e, kSimplifyBudget) ? simplify_radicals(e) : e;
}

std::string str(const ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

}  // namespace

matrix kinetic_residual(const SymbolicModel& s, const matrix& J2) {
  const matrix p = column(s.p);
  const matrix Minv_p = s.M_inv.mul(p);
  const matrix Mdinv_p = s.M_d_inv.mul(p);
  const matrix term1 = s.gradient_q(dot(p, Minv_p));
  const matrix term2 = s.Md_Minv.mul(s.gradient_q(dot(p, Mdinv_p)));
  const matrix term3 = J2.mul(Mdinv_p).mul_scalar(2);
  return s.G_perp.mul(term1.sub(term2).add(term3));
}

matrix potential_residual(const SymbolicModel& s) {
  const matrix inner = gradient(s.V, s.q).sub(s.Md_Minv.mul(gradient(s.V_d, s.q)));
  return s.G_perp.mul(inner);
}

J2Solution solve_J2(const SymbolicModel& s, const ZeroTester& tester) {
  if (s.structured) return solve_J2_structured(s, tester);
  const std::size_t n = s.n;
  J2Solution out;
  out.J2 = matrix(n, n);

  // Unknowns alpha_{ij,c}: coefficient of p_c in J2_ij, i < j.
  struct Unknown { std::size_t i, j, c; GiNaC::symbol sym; };
  std::vector<Unknown> unknowns;
  matrix J2(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t c = 0; c < n; ++c) {
        GiNaC::symbol a(fmt::format("alpha_{}{}_{}", i + 1, j + 1, c + 1));
        unknowns.push_back({i, j, c, a});
        J2(i, j) += a * s.p[c];
        J2(j, i) -= a * s.p[c];
      }
  out.unknowns = unknowns.size();

  // Equations: the coefficient of p_a p_b (a <= b) in each residual row.
  struct Equation { ex lhs; std::string where; };
  std::vector<Equation> equations;
  const matrix r = kinetic_residual(s, J2);
  for (unsigned row = 0; row < r.rows(); ++row) {
    const ex poly = GiNaC::expand(r(row, 0));
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a; b < n; ++b) {
        const ex coeff = a == b ? poly.coeff(s.p[a], 2)
                                : poly.coeff(s.p[a], 1).coeff(s.p[b], 1);
        equations.push_back({coeff, fmt::format("coefficient of {}*{} in kinetic row {}",
                                                str(s.p[a]), str(s.p[b]), row + 1)});
      }
  }
  out.equations = equations.size();

  // Every equation is affine in the unknowns: E = A alpha + c.
  const std::size_t E = equations.size(), U = unknowns.size();
  matrix A(E, U), c(E, 1);
  GiNaC::exmap zero_alpha;
  for (const Unknown& u : unknowns) zero_alpha[u.sym] = 0;
  for (std::size_t e = 0; e < E; ++e) {
    for (std::size_t u = 0; u < U; ++u) A(e, u) = equations[e].lhs.diff(unknowns[u].sym);
    c(e, 0) = equations[e].lhs.subs(zero_alpha);
  }

  GiNaC::exmap solution = zero_alpha;
  if (U > 0 && E > 0) {
    // Decide rank and pivots numerically at a generic point of the domain.
    GiNaC::exmap point = s.nominal();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& co = s.spec->coordinates[i];
      point[s.q[i]] = co.lo + (0.3 + 0.1 * static_cast<double>(i)) * (co.hi - co.lo) * 0.5 +
                      0.05 * (co.hi - co.lo);
    }
    const Eigen::MatrixXd An = to_eigen(A, point);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(An);
    lu.setThreshold(1e-10);
    const auto rank = static_cast<std::size_t>(lu.rank());
    out.rank = rank;
    // P A Q = L U. Eigen's P sends row r of A to row P.indices()[r] of P A,
    // so the row at pivot position i is the r with P.indices()[r] = i; Q's
    // indices already name the columns of A. (Taking P.indices()[i] as the
    // row picks a zero row of A as a pivot when M_d = M is constant.)
    std::vector<std::size_t> row_at(E);
    for (std::size_t r = 0; r < E; ++r)
      row_at[static_cast<std::size_t>(lu.permutationP().indices()[static_cast<Eigen::Index>(r)])] = r;
    std::vector<std::size_t> pivot_rows, pivot_cols;
    for (std::size_t i = 0; i < rank; ++i) {
      pivot_rows.push_back(row_at[i]);
      pivot_cols.push_back(static_cast<std::size_t>(lu.permutationQ().indices()[static_cast<Eigen::Index>(i)]));
    }
    std::vector<bool> is_pivot_col(U, false);
    for (std::size_t col : pivot_cols) is_pivot_col[col] = true;
    for (std::size_t u = 0; u < U; ++u)
      if (!is_pivot_col[u])
        out.free_unknowns.push_back(fmt::format("J2({},{}) coefficient of {}", unknowns[u].i + 1,
                                                unknowns[u].j + 1, str(s.p[unknowns[u].c])));
    if (rank > 0) {
      matrix A_pivot(rank, rank), bs(rank, 1), vars(rank, 1);
      for (std::size_t i = 0; i < rank; ++i) {
        for (std::size_t j = 0; j < rank; ++j) A_pivot(i, j) = A(pivot_rows[i], pivot_cols[j]);
        bs(i, 0) = -c(pivot_rows[i], 0);
        vars(i, 0) = unknowns[pivot_cols[i]].sym;
      }
      const matrix x = A_pivot.solve(vars, bs);
      for (std::size_t i = 0; i < rank; ++i)
        solution[unknowns[pivot_cols[i]].sym] = simplified_within_budget(x(i, 0));
    }
  }

  // Consistency: every equation must hold with the solution substituted.
  // J2 is returned either way, so that the kinetic check can show where the
  // residual of the best candidate does not vanish.
  out.J2 = map_entries(subs(J2, solution), [](const ex& e) { return simplified_within_budget(e); });
  for (const Equation& eq : equations) {
    const ex residual = eq.lhs.subs(solution);
    const ZeroVerdict v = tester.test(residual);
    if (!v.is_zero) {
      out.fail(eq.where, v);
      return out;
    }
  }
  out.consistent = true;
  return out;
}

}  // namespace idapbc
