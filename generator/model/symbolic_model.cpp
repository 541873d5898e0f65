#include "model/symbolic_model.hpp"

#include "zero/expression_size.hpp"
#include "zero/pythagorean.hpp"

#include <stdexcept>
#include <string>

namespace idapbc {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

double lower_of(const Constant& c) { return c.value > 0 ? 0.5 * c.value : c.value - 1; }
double upper_of(const Constant& c) { return c.value > 0 ? 2.0 * c.value : c.value + 1; }

}  // namespace

namespace {

/// (-1)^j det(G without row j): G_perp G = 0 by Laplace expansion of
/// det[g_c | G] = 0, and |G_perp|^2 = det(G^T G) (Cauchy-Binet).
matrix cross_product_annihilator(const matrix& G) {
  const unsigned n = G.rows(), m = G.cols();
  matrix G_perp(1, n);
  for (unsigned j = 0; j < n; ++j) {
    matrix minor(m, m);
    for (unsigned r = 0, row = 0; r < n; ++r) {
      if (r == j) continue;
      for (unsigned c = 0; c < m; ++c) minor(row, c) = G(r, c);
      ++row;
    }
    const ex det = m == 0 ? ex(1) : minor.determinant();
    G_perp(0, j) = GiNaC::normal(fold_sin_squares(j % 2 ? -det : det));
  }
  return G_perp;
}

}  // namespace

matrix left_annihilator(const matrix& G, const Symbols& q, const GiNaC::exmap& sample_point) {
  const unsigned n = G.rows(), m = G.cols();
  if (m == n) return matrix(0, n);
  if (n - m == 1 && depends_on(G, q)) return cross_product_annihilator(G);
  const Eigen::MatrixXd Gn = to_eigen(G, sample_point);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(Gn);
  if (lu.rank() < static_cast<Eigen::Index>(m))
    throw std::runtime_error("G is rank-deficient at the nominal point");
  // P G Q = L U, and Eigen's P sends row r of G to row P.indices()[r]: the
  // rows r with P.indices()[r] < m are the pivot rows, an invertible m x m
  // block B of G. (Reading P.indices()[0..m) as the rows is only right when
  // P is its own inverse; G = [0; I_2] with n = 3 gives a singular B.)
  std::vector<unsigned> pivot, rest;
  std::vector<bool> is_pivot(n, false);
  for (unsigned r = 0; r < n; ++r)
    is_pivot[r] = lu.permutationP().indices()[static_cast<Eigen::Index>(r)] < static_cast<Eigen::Index>(m);
  for (unsigned i = 0; i < n; ++i) (is_pivot[i] ? pivot : rest).push_back(i);
  matrix B(m, m), C(n - m, m);
  for (unsigned i = 0; i < m; ++i)
    for (unsigned j = 0; j < m; ++j) B(i, j) = G(pivot[i], j);
  for (unsigned i = 0; i < n - m; ++i)
    for (unsigned j = 0; j < m; ++j) C(i, j) = G(rest[i], j);
  // G_perp = [-C B^-1 | I] (columns in the original row order of G).
  const matrix CBinv = C.mul(symbolic_inverse(B));
  matrix G_perp(n - m, n);
  for (unsigned i = 0; i < n - m; ++i) {
    for (unsigned j = 0; j < m; ++j) G_perp(i, pivot[j]) = GiNaC::normal(fold_sin_squares(-CBinv(i, j)));
    G_perp(i, rest[i]) = 1;
  }
  return G_perp;
}

namespace {

bool same_matrix(const matrix& a, const matrix& b) {
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j)
      if (!(a(i, j) - b(i, j)).is_zero()) return false;
  return true;
}

}  // namespace

SymbolicModel build_model(const Spec& spec, Derivation derivation) {
  SymbolicModel s;
  s.spec = &spec;
  s.n = spec.n();
  s.m = spec.m();
  s.k = spec.k();
  for (const Coordinate& c : spec.coordinates) {
    s.q.push_back(c.q);
    s.q_dot.push_back(c.q_dot);
    s.q_ddot.push_back(c.q_ddot);
  }
  for (const auto& p : spec.momenta) s.p.push_back(p);
  for (std::size_t i = 0; i < s.k; ++i) {
    s.beta.push_back(spec.uncertain[i].beta);
    s.beta_hat.push_back(spec.uncertain[i].beta_hat);
    s.gamma.push_back(GiNaC::possymbol("gamma" + std::to_string(i + 1)));
  }
  for (const Constant& c : spec.parameters) s.parameters.push_back(c.symbol);
  for (const Constant& c : spec.gains) s.gains.push_back(c.symbol);
  for (const Constant& c : spec.design_constants) s.gains.push_back(c.symbol);

  s.M = spec.M.value;
  s.V = spec.V.value;
  s.G = spec.G.value;
  s.M_d = spec.M_d.value;
  s.M_d_is_M = same_matrix(s.M, s.M_d);
  s.structured = derivation == Derivation::Structured ||
                 (derivation == Derivation::Auto && s.n >= 3);
  // Symbolic: closed-form inverses. A small system whose closed forms are
  // already large (long entries) goes structured under Auto rather than
  // simplify without bound.
  if (!s.structured) {
    const auto over_budget = [](const matrix& inverse) {
      for (unsigned i = 0; i < inverse.rows(); ++i)
        for (unsigned j = 0; j < inverse.cols(); ++j)
          if (!within_budget(inverse(i, j), kSimplifyBudget / 4)) return true;
      return false;
    };
    try {
      s.M_inv = symbolic_inverse(s.M);
    } catch (const std::exception&) {  // singular: the M check fails
      s.M_singular = true;
      s.M_inv = matrix(s.n, s.n);
    }
    try {
      s.M_d_inv = s.M_d_is_M ? s.M_inv : symbolic_inverse(s.M_d);
    } catch (const std::exception&) {  // GiNaC: "singular matrix"; the M_d check fails
      s.M_d_singular = true;
      s.M_d_inv = matrix(s.n, s.n);
    }
    s.structured = derivation == Derivation::Auto && !s.M_singular &&
                   (over_budget(s.M_inv) || (!s.M_d_singular && over_budget(s.M_d_inv)));
  }
  if (s.structured) {
    // Symbols for every inverse that depends on q; a constant matrix (PVTOL's
    // M = I) keeps its exact closed-form inverse.
    s.M_d_singular = false;
    const auto invert = [&](const matrix& a, const char* base) {
      if (!depends_on(a, s.q)) return symbolic_inverse(a);
      s.inverses.emplace_back(a, base, s.q);
      return s.inverses.back().inverse();
    };
    try {
      s.M_inv = invert(s.M, "Minv");
    } catch (const std::exception&) {  // a constant singular M
      s.M_singular = true;
      s.M_inv = matrix(s.n, s.n);
    }
    try {
      s.M_d_inv = s.M_d_is_M ? s.M_inv : invert(s.M_d, "Mdinv");
    } catch (const std::exception&) {  // a constant singular M_d
      s.M_d_singular = true;
      s.M_d_inv = matrix(s.n, s.n);
    }
  }
  s.Md_Minv = s.M_d_is_M ? identity(s.n) : s.M_d.mul(s.M_inv);
  if (s.inverses.empty())
    s.Md_Minv = map_entries(s.Md_Minv, [](const ex& e) { return GiNaC::normal(e); });
  s.V_d = spec.V_d.value;
  s.Kv = spec.Kv.value;
  s.J2 = spec.solve_J2 ? matrix(s.n, s.n) : spec.J2.value;
  s.Phi = s.k > 0 ? spec.Phi.value : matrix(0, s.n);
  s.Gamma = diagonal(s.gamma);
  s.q_star = column(spec.q_star);
  const matrix qdot = s.M_inv.mul(column(s.p));
  for (std::size_t i = 0; i < s.n; ++i) s.q_dot_from_p[s.q_dot[i]] = qdot(i, 0);

  GiNaC::exmap point = s.nominal();
  for (std::size_t i = 0; i < s.n; ++i)
    point[s.q[i]] = 0.5 * (spec.coordinates[i].lo + spec.coordinates[i].hi) +
                    0.1234 * (spec.coordinates[i].hi - spec.coordinates[i].lo);
  s.G_perp = left_annihilator(s.G, s.q, point);
  return s;
}

ex SymbolicModel::diff_q(const ex& e, std::size_t i) const {
  const GiNaC::symbol& qi = GiNaC::ex_to<GiNaC::symbol>(q[i]);
  ex d = e.diff(qi);
  for (const InverseSymbols& inv : inverses)
    for (std::size_t k = 0; k < inv.symbols().size(); ++k) {
      const ex& sym = inv.symbols()[k];
      if (!e.has(sym)) continue;
      const auto [a, b] = inv.position(k);
      d += e.diff(GiNaC::ex_to<GiNaC::symbol>(sym)) * inv.derivative(i)(a, b);
    }
  return d;
}

matrix SymbolicModel::gradient_q(const ex& f) const {
  matrix g(n, 1);
  for (std::size_t i = 0; i < n; ++i) g(i, 0) = diff_q(f, i);
  return g;
}

matrix SymbolicModel::jacobian_q(const matrix& f) const {
  matrix j(f.rows(), n);
  for (unsigned r = 0; r < f.rows(); ++r)
    for (std::size_t c = 0; c < n; ++c) j(r, c) = diff_q(f(r, 0), c);
  return j;
}

bool SymbolicModel::complete(GiNaC::exmap& point) const {
  for (const InverseSymbols& inv : inverses)
    if (!inv.complete(point)) return false;
  return true;
}

DependentSymbols SymbolicModel::dependent_symbols() const {
  DependentSymbols d;
  for (const InverseSymbols& inv : inverses)
    d.symbols.insert(d.symbols.end(), inv.symbols().begin(), inv.symbols().end());
  if (!inverses.empty()) d.complete = [this](GiNaC::exmap& point) { return complete(point); };
  return d;
}

GiNaC::exmap SymbolicModel::nominal() const {
  GiNaC::exmap v;
  for (const Constant& c : spec->parameters) v[c.symbol] = c.value;
  for (const Constant& c : spec->gains) v[c.symbol] = c.value;
  for (const Constant& c : spec->design_constants) v[c.symbol] = c.value;
  for (std::size_t i = 0; i < k; ++i)
    v[gamma[i]] = i < spec->gamma.size() ? spec->gamma[i] : 1.0;
  return v;
}

GiNaC::exmap SymbolicModel::at_equilibrium() const {
  GiNaC::exmap v = nominal();
  for (std::size_t i = 0; i < n; ++i) {
    v[q[i]] = GiNaC::evalf(q_star(i, 0).subs(nominal()));
    v[p[i]] = 0;
    v[q_dot[i]] = 0;
    v[q_ddot[i]] = 0;
  }
  complete(v);
  return v;
}

std::vector<SampleBox> SymbolicModel::sample_boxes(Boxes which) const {
  std::vector<SampleBox> boxes;
  for (std::size_t i = 0; i < n; ++i)
    boxes.push_back({q[i], spec->coordinates[i].lo, spec->coordinates[i].hi});
  for (const Constant& c : spec->parameters) boxes.push_back({c.symbol, lower_of(c), upper_of(c)});
  for (const Constant& c : spec->gains) boxes.push_back({c.symbol, lower_of(c), upper_of(c)});
  for (const Constant& c : spec->design_constants)
    boxes.push_back({c.symbol, lower_of(c), upper_of(c)});
  for (std::size_t i = 0; i < k; ++i) boxes.push_back({gamma[i], 0.1, 2.0});
  auto add_all = [&](const Symbols& syms, double lo, double hi) {
    for (const ex& s : syms) boxes.push_back({s, lo, hi});
  };
  if (which.momenta) add_all(p, spec->p_lo, spec->p_hi);
  if (which.velocities) add_all(q_dot, -2, 2);
  if (which.accelerations) add_all(q_ddot, -2, 2);
  if (which.betas) {
    add_all(beta, -1, 1);
    add_all(beta_hat, -1, 1);
  }
  return boxes;
}

}  // namespace idapbc
