#include "model/control_laws.hpp"

#include "zero/expression_size.hpp"

namespace idapbc {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// The symbolic derivation simplifies every law into its shortest rational
// form; the structured one keeps the expression graph as built (its sums of
// products over the inverse's symbols are what the code should compute, and
// simplifying them is what does not scale).
// (Expressions free of the inverse's symbols and small, such as the plant's,
// are still simplified.)
// (simplify_radicals treats the inverse's symbols as independent atoms,
// which is sound: it only ever proves less.)
// Past the node budget an expression is kept as built in either derivation:
// the simplification is what could grow without bound.
ex simplified(const SymbolicModel&, const ex& e) {
  if (!within_budget(e, kSimplifyBudget)) return e;
  return simplify_radicals(e);
}

matrix simplified(const SymbolicModel& s, const matrix& a) {
  return map_entries(a, [&](const ex& e) { return simplified(s, e); });
}

matrix at_zero_acceleration(const SymbolicModel& s, const matrix& a) {
  GiNaC::exmap zero;
  for (const ex& x : s.q_ddot) zero[x] = 0;
  return subs(a, zero);
}

/// (G^T G)^-1 G^T: the left inverse that projects onto the actuated directions.
matrix left_inverse(const matrix& G) {
  const matrix Gt = G.transpose();
  return symbolic_inverse(Gt.mul(G)).mul(Gt);
}

AdaptiveLawDesign make_law(const SymbolicModel& s, const matrix& beta_hat_dot,
                           const ex& remainder) {
  AdaptiveLawDesign law;
  law.beta_hat_dot = simplified(s, beta_hat_dot);
  law.B1 = simplified(s, jacobian(law.beta_hat_dot, s.q_ddot));
  law.b0 = simplified(s, at_zero_acceleration(s, law.beta_hat_dot));
  law.remainder = simplified(s, remainder);
  return law;
}

}  // namespace

ControlDesign derive_control(const SymbolicModel& s) {
  ControlDesign d;
  const matrix p = column(s.p);
  const matrix q_dot = column(s.q_dot);
  const matrix q_ddot = column(s.q_ddot);
  const matrix beta = column(s.beta);
  const matrix beta_hat = column(s.beta_hat);
  const matrix Gt = s.G.transpose();
  const matrix G_left = left_inverse(s.G);

  d.H = ex(1) / 2 * dot(p, s.M_inv.mul(p)) + s.V;
  d.H_d = ex(1) / 2 * dot(p, s.M_d_inv.mul(p)) + s.V_d;
  d.grad_q_H = s.gradient_q(d.H);
  d.grad_q_Hd = s.gradient_q(d.H_d);
  d.Md_inv_p = s.M_d_inv.mul(p);
  d.y_d = simplified(s, Gt.mul(d.Md_inv_p));
  d.damping = simplified(s, dot(d.y_d, s.Kv.mul(d.y_d)));

  // Energy shaping and damping injection (docs/mathematics.md §7).
  const matrix shaped = d.grad_q_H.sub(s.Md_Minv.mul(d.grad_q_Hd))
                            .add(s.J2.mul(d.Md_inv_p));
  d.u_es = simplified(s, G_left.mul(shaped));
  d.u_di = simplified(s, s.Kv.mul(Gt).mul(d.Md_inv_p).mul_scalar(-1));

  // Adaptive compensation of the matched part of Phi^T beta_hat.
  d.Pi_G = map_entries(s.G.mul(G_left), [](const ex& e) { return GiNaC::normal(e); });
  const matrix Phi_T = s.Phi.transpose();
  d.Phi_T_beta_hat = Phi_T.mul(beta_hat);
  d.compensation = simplified(s, G_left.mul(d.Phi_T_beta_hat));
  d.u_di_star = d.u_di.add(d.compensation);
  d.u_star = d.u_es.add(d.u_di_star);
  d.U1 = simplified(s, jacobian(d.u_star, s.q_ddot));
  d.u0 = simplified(s, at_zero_acceleration(s, d.u_star));

  const matrix unmatched_projector = identity(s.n).sub(d.Pi_G);
  const matrix Phi_T_beta = Phi_T.mul(beta);
  d.matched_part = simplified(s, d.Pi_G.mul(Phi_T_beta));
  d.unmatched_part = simplified(s, unmatched_projector.mul(Phi_T_beta));

  // The two candidate laws and their predicted remainders of d/dt H_d*.
  const matrix w_t = d.Md_inv_p.transpose();
  d.paper = make_law(s, s.Gamma.mul(s.Phi).mul(d.Md_inv_p).mul_scalar(-1),
                     -w_t.mul(unmatched_projector).mul(d.Phi_T_beta_hat)(0, 0));
  d.matched = make_law(s, s.Gamma.mul(s.Phi).mul(d.Pi_G).mul(d.Md_inv_p).mul_scalar(-1),
                       -w_t.mul(unmatched_projector).mul(Phi_T_beta)(0, 0));
  d.dHd_dt_standard = simplified(s, -d.damping - dot(d.Md_inv_p, Phi_T_beta));
  d.needs_acceleration = depends_on(d.u_star, s.q_ddot) ||
                         depends_on(d.paper.beta_hat_dot, s.q_ddot) ||
                         depends_on(d.matched.beta_hat_dot, s.q_ddot);

  // The true plant: p_dot = d/dt(M q_dot) = -grad_q H + G u - Phi^T beta, with
  // Phi^T beta = A q_ddot + b split off the accelerations.
  d.momentum = s.M.mul(q_dot);
  matrix M_dot(s.n, s.n);
  for (std::size_t c = 0; c < s.n; ++c)
    M_dot = M_dot.add(map_entries(s.M, [&](const ex& e) {
      return e.diff(GiNaC::ex_to<GiNaC::symbol>(s.q[c])) * s.q_dot[c];
    }));
  d.momentum_rate = simplified(s, s.M.mul(q_ddot).add(M_dot.mul(q_dot)));
  const matrix A = jacobian(Phi_T_beta, s.q_ddot);
  const matrix b = at_zero_acceleration(s, Phi_T_beta);
  d.plant_mass = simplified(s, s.M.add(A));
  d.plant_force = simplified(s, M_dot.mul(q_dot).mul_scalar(-1)
                                 .add(gradient(dot(q_dot, s.M.mul(q_dot)), s.q).mul_scalar(ex(1) / 2))
                                 .sub(gradient(s.V, s.q))
                                 .sub(b));
  return d;
}

ex derived_remainder(const SymbolicModel& s, const ControlDesign& d, AdaptiveLaw which) {
  const matrix beta = column(s.beta);
  const matrix beta_hat = column(s.beta_hat);
  const matrix p = column(s.p);
  // Closed loop in (q, p): the controller's q_dot is M^-1 p.
  const matrix u_star = subs(d.u_star, s.q_dot_from_p);
  const matrix Phi_T_beta = subs(s.Phi.transpose().mul(beta), s.q_dot_from_p);
  const matrix p_dot = d.grad_q_H.mul_scalar(-1).add(s.G.mul(u_star)).sub(Phi_T_beta);
  const matrix q_dot = s.M_inv.mul(p);
  const matrix beta_hat_dot = subs(d.law(which).beta_hat_dot, s.q_dot_from_p);
  matrix Gamma_inv(s.k, s.k);
  for (std::size_t i = 0; i < s.k; ++i) Gamma_inv(i, i) = 1 / s.gamma[i];
  const ex estimate_term =
      dot(beta.sub(beta_hat), Gamma_inv.mul(beta_hat_dot));
  const ex dHd_star = dot(d.grad_q_Hd, q_dot) + dot(d.Md_inv_p, p_dot) - estimate_term;
  return dHd_star + d.damping.subs(s.q_dot_from_p);
}

}  // namespace idapbc
