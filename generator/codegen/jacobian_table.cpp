#include "codegen/jacobian_table.hpp"

#include <stdexcept>

namespace idapbc {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

/// sign() (GiNaC's csgn) may appear in Phi, e.g. Coulomb friction sign(q_dot).
/// Its derivative is 0 away from the switching surface, which is what a stiff
/// integrator's Newton iteration needs; GiNaC leaves it as D[0](csgn)(x).
struct DropSignDerivatives : GiNaC::map_function {
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::fderivative>(e) &&
        GiNaC::ex_to<GiNaC::fderivative>(e).get_serial() == GiNaC::csgn_SERIAL::serial)
      return 0;
    return e.map(*this);
  }
};

matrix without_sign_derivatives(const matrix& j) {
  DropSignDerivatives drop;
  matrix out(j.rows(), j.cols());
  for (unsigned r = 0; r < j.rows(); ++r)
    for (unsigned c = 0; c < j.cols(); ++c) out(r, c) = drop(j(r, c));
  return out;
}

/// d f / d x of a column f by the symbols x (no inverse symbols depend on them).
matrix jacobian_by(const matrix& f, const Symbols& x) {
  matrix j(f.rows(), x.size());
  for (unsigned r = 0; r < f.rows(); ++r)
    for (std::size_t c = 0; c < x.size(); ++c)
      j(r, c) = f(r, 0).diff(GiNaC::ex_to<GiNaC::symbol>(x[c]));
  return without_sign_derivatives(j);
}

/// s.jacobian_q(f), with sign()'s derivative 0 as in jacobian_by.
matrix jacobian_q(const SymbolicModel& s, const matrix& f) {
  return without_sign_derivatives(s.jacobian_q(f));
}

/// [dG/dq_1 | ... | dG/dq_n], n x (m n), by diff_q.
matrix input_matrix_derivatives(const SymbolicModel& s) {
  matrix out(s.n, s.m * s.n);
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::size_t r = 0; r < s.n; ++r)
      for (std::size_t c = 0; c < s.m; ++c) out(r, i * s.m + c) = s.diff_q(s.G(r, c), i);
  return out;
}

}  // namespace

std::string jacobian_type(const std::string& shape) {
  if (shape == "nn") return "MatNN";
  if (shape == "mn") return "MatMN";
  if (shape == "kn") return "MatKN";
  if (shape == "mk") return "MatMK";
  if (shape == "kk") return "MatKK";
  if (shape == "nmn") return "MatNMN";
  throw std::logic_error("unknown Jacobian output shape " + shape);
}

std::vector<FunctionSpec> jacobian_table(const Verification& v) {
  const ControlDesign& d = v.design;
  const SymbolicModel& s = v.model;
  using A = Arg;
  std::vector<FunctionSpec> f;

  // The plant's residual r = G u + force - mass q_ddot at a given q_ddot; its
  // G u part is returned as dG/dq so that u need not be an argument.
  const matrix residual = d.plant_force.sub(d.plant_mass.mul(column(s.q_ddot)));
  f.push_back({"plant", "Derivatives of the true plant's residual at a fixed acceleration.",
               "r = G u + force - mass q_ddot: r_q = d(force - mass q_ddot)/dq, r_q_dot likewise, "
               "G_q = [dG/dq_1 ... dG/dq_n] (docs/mathematics.md §13)",
               {A::Q, A::QDot, A::QDdot, A::Beta},
               {{"r_q", "nn", jacobian_q(s, residual)},
                {"r_q_dot", "nn", jacobian_by(residual, s.q_dot)},
                {"G_q", "nmn", input_matrix_derivatives(s)}},
               "PlantJacobian", true});

  // The controllers as functions of the state: p = M(q) q_dot substituted,
  // so that d/dq carries dp/dq.
  GiNaC::exmap p_from_q_dot;
  const matrix p_of_q_dot = s.M.mul(column(s.q_dot));
  for (std::size_t i = 0; i < s.n; ++i) p_from_q_dot[s.p[i]] = p_of_q_dot(i, 0);
  const matrix u = subs(d.u_es.add(d.u_di), p_from_q_dot);
  f.push_back({"standard", "Derivatives of the standard control by the state.",
               "u = u_es + u_di with p = M(q) q_dot: u_q = du/dq, u_q_dot = du/dq_dot "
               "(docs/mathematics.md §13)",
               {A::Q, A::QDot},
               {{"u_q", "mn", jacobian_q(s, u)}, {"u_q_dot", "mn", jacobian_by(u, s.q_dot)}},
               "StandardJacobian", false});
  const matrix u_star = subs(d.u_star, p_from_q_dot);
  for (const auto& [name, law] : {std::pair<std::string, const AdaptiveLawDesign*>{"paper", &d.paper},
                                  {"matched", &d.matched}}) {
    const matrix rate = subs(law->beta_hat_dot, p_from_q_dot);
    f.push_back({"adaptive_" + name,
                 "Derivatives of u* and the \"" + name +
                     "\" law by the state at a fixed acceleration.",
                 "u* and beta_hat_dot with p = M(q) q_dot, by q, q_dot and beta_hat "
                 "(the q_ddot derivatives are U1 and B1) (docs/mathematics.md §13)",
                 {A::Q, A::QDot, A::QDdot, A::BetaHat},
                 {{"u_q", "mn", jacobian_q(s, u_star)},
                  {"u_q_dot", "mn", jacobian_by(u_star, s.q_dot)},
                  {"u_beta_hat", "mk", jacobian_by(u_star, s.beta_hat)},
                  {"b_q", "kn", jacobian_q(s, rate)},
                  {"b_q_dot", "kn", jacobian_by(rate, s.q_dot)},
                  {"b_beta_hat", "kk", jacobian_by(rate, s.beta_hat)}},
                 "AdaptiveJacobian", false});
  }
  return f;
}

}  // namespace idapbc
