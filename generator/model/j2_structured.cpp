// solve_J2_structured (model/matching.hpp): J2 from the kinetic PDE in the
// coordinates z = M_d^-1 p, where the unknowns' coefficients are entries of
// G_perp alone.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/matching.hpp"
#include "zero/expression_size.hpp"
#include "zero/pythagorean.hpp"

namespace idapbc {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

struct Unknown {
  std::size_t i, j, c;
  GiNaC::symbol sym;
};

/// Smallest |e| over a fixed grid of the domain (9 values per coordinate
/// e depends on, at most 3 of them; seeded points past that), nominal
/// parameters: how far from singular a pivot is wherever the loop may go.
double grid_floor(const SymbolicModel& s, const ex& e) {
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < s.n; ++i)
    if (e.has(s.q[i])) used.push_back(i);
  const GiNaC::exmap nominal = s.nominal();
  std::vector<GiNaC::exmap> points;
  const int per_axis = 9;
  const std::size_t axes = std::min<std::size_t>(used.size(), 3);
  std::size_t total = 1;
  for (std::size_t a = 0; a < axes; ++a) total *= per_axis;
  for (std::size_t k = 0; k < total; ++k) {
    GiNaC::exmap pt = nominal;
    std::size_t rest = k;
    for (std::size_t a = 0; a < used.size(); ++a) {
      const auto& c = s.spec->coordinates[used[a]];
      const int step = a < axes ? static_cast<int>(rest % per_axis) : (static_cast<int>(k) * 7 + 3) % per_axis;
      rest /= per_axis;
      // Grid nodes inside the open box, both ends included up to 1e-6.
      const double t = 1e-6 + (1 - 2e-6) * step / (per_axis - 1);
      pt[s.q[used[a]]] = c.lo + t * (c.hi - c.lo);
    }
    points.push_back(pt);
  }
  double floor = std::numeric_limits<double>::infinity();
  for (const GiNaC::exmap& pt : points) {
    const ex v = GiNaC::evalf(e.subs(pt));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return 0;
    floor = std::min(floor, std::abs(GiNaC::ex_to<GiNaC::numeric>(v).to_double()));
  }
  return floor;
}

/// Pivot preference: a number (largest first), then an entry free of q, then
/// the largest grid floor. Lower is better.
std::pair<int, double> pivot_rank(const SymbolicModel& s, const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return {0, -std::abs(GiNaC::ex_to<GiNaC::numeric>(e).to_double())};
  if (!depends_on(e, s.q)) return {1, 0};
  return {2, -grid_floor(s, e)};
}

}  // namespace

J2Solution solve_J2_structured(const SymbolicModel& s, const ZeroTester& tester) {
  const std::size_t n = s.n, rows = s.G_perp.rows();
  J2Solution out;
  out.J2 = matrix(n, n);

  // Unknowns beta_{ij,c}: the coefficient of z_c in J2_ij, i < j.
  std::vector<Unknown> unknowns;
  Symbols zeta;
  for (std::size_t c = 0; c < n; ++c) zeta.push_back(GiNaC::realsymbol(fmt::format("z{}", c + 1)));
  matrix J2z(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t c = 0; c < n; ++c) {
        GiNaC::symbol b(fmt::format("beta_{}{}_{}", i + 1, j + 1, c + 1));
        unknowns.push_back({i, j, c, b});
        J2z(i, j) += b * zeta[c];
        J2z(j, i) -= b * zeta[c];
      }
  out.unknowns = unknowns.size();
  const std::size_t U = unknowns.size();

  // Q_r of the doc comment; N = M^-1 M_d is the identity when M_d = M.
  const matrix N = s.M_d_is_M ? identity(n) : s.M_inv.mul(s.M_d);
  const matrix W = s.G_perp.mul(s.Md_Minv);
  std::vector<matrix> dM, dMd;
  for (std::size_t i = 0; i < n; ++i) {
    const auto d = [&](const matrix& a) {
      return map_entries(a, [&](const ex& e) { return e.diff(GiNaC::ex_to<GiNaC::symbol>(s.q[i])); });
    };
    dM.push_back(d(s.M));
    dMd.push_back(d(s.M_d));
  }
  const matrix Nt = N.transpose();
  std::vector<matrix> Q;
  for (unsigned r = 0; r < rows; ++r) {
    matrix q(n, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!s.G_perp(r, i).is_zero()) q = q.sub(Nt.mul(dM[i]).mul(N).mul_scalar(s.G_perp(r, i)));
      if (!W(r, i).is_zero()) q = q.add(dMd[i].mul_scalar(W(r, i)));
    }
    Q.push_back(q);
  }

  // Equations e = (row, a <= b): A(e, :) beta + c(e) = 0.
  const matrix skew_term = s.G_perp.mul(J2z).mul(column(zeta)).mul_scalar(2);
  std::vector<std::string> where;
  std::vector<std::vector<ex>> A;
  std::vector<ex> c;
  for (unsigned r = 0; r < rows; ++r) {
    const ex poly = GiNaC::expand(skew_term(r, 0));
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a; b < n; ++b) {
        const ex coeff = a == b ? poly.coeff(zeta[a], 2) : poly.coeff(zeta[a], 1).coeff(zeta[b], 1);
        std::vector<ex> row(U);
        for (std::size_t u = 0; u < U; ++u)
          row[u] = GiNaC::normal(fold_sin_squares(coeff.diff(unknowns[u].sym)));
        A.push_back(row);
        c.push_back(a == b ? Q[r](a, a) : Q[r](a, b) + Q[r](b, a));
        where.push_back(fmt::format("coefficient of z{}*z{} in kinetic row {} (z = M_d^-1 p)",
                                    a + 1, b + 1, r + 1));
      }
  }
  const std::size_t E = A.size();
  out.equations = E;

  // Exact elimination on a copy to choose pivots column by column.
  std::vector<std::vector<ex>> work = A;
  std::vector<bool> row_used(E, false);
  std::vector<std::size_t> pivot_rows, pivot_cols;
  for (std::size_t u = 0; u < U; ++u) {
    std::size_t best = E;
    std::pair<int, double> best_rank{3, 0};
    for (std::size_t e = 0; e < E; ++e) {
      if (row_used[e] || work[e][u].is_zero()) continue;
      const auto rank = pivot_rank(s, work[e][u]);
      if (rank < best_rank) {
        best_rank = rank;
        best = e;
      }
    }
    if (best == E) continue;
    row_used[best] = true;
    pivot_rows.push_back(best);
    pivot_cols.push_back(u);
    for (std::size_t e = 0; e < E; ++e) {
      if (row_used[e] || work[e][u].is_zero()) continue;
      const ex factor = work[e][u] / work[best][u];
      for (std::size_t v = u; v < U; ++v)
        work[e][v] = GiNaC::normal(fold_sin_squares(work[e][v] - factor * work[best][v]));
    }
  }
  out.rank = pivot_rows.size();
  std::vector<bool> is_pivot_col(U, false);
  for (std::size_t col : pivot_cols) is_pivot_col[col] = true;
  for (std::size_t u = 0; u < U; ++u)
    if (!is_pivot_col[u])
      out.free_unknowns.push_back(fmt::format("J2({},{}) coefficient of z{} (z = M_d^-1 p)",
                                              unknowns[u].i + 1, unknowns[u].j + 1,
                                              unknowns[u].c + 1));

  // The pivot block is a matrix of G_perp entries: invert it symbolically,
  // then beta = -B^-1 c, linear in the (structured) c.
  GiNaC::exmap solution;
  for (const Unknown& u : unknowns) solution[u.sym] = 0;
  const std::size_t R = pivot_rows.size();
  if (R > 0) {
    matrix B(R, R);
    for (std::size_t i = 0; i < R; ++i)
      for (std::size_t j = 0; j < R; ++j) B(i, j) = A[pivot_rows[i]][pivot_cols[j]];
    const matrix B_inv = symbolic_inverse(B);
    for (std::size_t i = 0; i < R; ++i) {
      ex value = 0;
      for (std::size_t j = 0; j < R; ++j)
        if (!B_inv(i, j).is_zero()) value -= B_inv(i, j) * c[pivot_rows[j]];
      // Cancellations such as (cos^2 + sin^2 - 1)/cos q3 = 0 are folded while
      // the entry is small; the inverse's symbols stay atoms.
      solution[unknowns[pivot_cols[i]].sym] =
          within_budget(value, kSimplifyBudget) ? simplify_radicals(value) : value;
    }
  }

  // J2_ij = beta_ij^T z with z = M_d^-1 p.
  const matrix z = s.M_d_inv.mul(column(s.p));
  for (const Unknown& u : unknowns) {
    const ex term = solution[u.sym] * z(u.c, 0);
    out.J2(u.i, u.j) += term;
    out.J2(u.j, u.i) -= term;
  }

  // Consistency: the equations left out of the pivot block must hold too.
  for (std::size_t e = 0; e < E; ++e) {
    if (row_used[e]) continue;
    ex residual = c[e];
    for (std::size_t u = 0; u < U; ++u)
      if (!A[e][u].is_zero()) residual += A[e][u] * solution[unknowns[u].sym];
    const ZeroVerdict v = tester.test(residual);
    if (!v.is_zero) {
      out.fail(where[e], v);
      return out;
    }
  }
  out.consistent = true;
  return out;
}

}  // namespace idapbc
