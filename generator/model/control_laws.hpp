// Everything the controller and the runtime compute, derived symbolically
// from a verified model (docs/mathematics.md §3, §7-§9: control laws, adaptive laws,
// the affine q_ddot split, the d/dt H_d* remainders and the true plant).
#pragma once

#include "model/symbolic_model.hpp"

namespace idapbc {

/// One adaptive law and what it implies.
struct AdaptiveLawDesign {
  GiNaC::matrix beta_hat_dot;  ///< k x 1, in (q, q_dot, q_ddot, p)
  GiNaC::matrix b0, B1;        ///< beta_hat_dot = b0 + B1 q_ddot (k x 1, k x n)
  /// The predicted d/dt H_d* (docs/mathematics.md §8) + y_d^T Kv y_d (in q, p, q_dot, q_ddot, beta, beta_hat).
  GiNaC::ex remainder;
};

struct ControlDesign {
  GiNaC::ex H, H_d;             ///< H = 1/2 p^T M^-1 p + V, H_d = 1/2 p^T M_d^-1 p + V_d
  GiNaC::matrix grad_q_H, grad_q_Hd;
  GiNaC::matrix Md_inv_p;       ///< M_d^-1 p = grad_p H_d
  GiNaC::matrix y_d;            ///< G^T M_d^-1 p (m x 1)
  GiNaC::matrix u_es, u_di;     ///< standard IDA-PBC (m x 1 each), in (q, p)
  GiNaC::matrix Pi_G;           ///< G (G^T G)^-1 G^T
  GiNaC::matrix Phi_T_beta_hat; ///< Phi^T beta_hat (n x 1)
  GiNaC::matrix compensation;   ///< (G^T G)^-1 G^T Phi^T beta_hat (m x 1)
  GiNaC::matrix u_di_star;      ///< u_di + compensation
  GiNaC::matrix u_star;         ///< u_es + u_di_star
  GiNaC::matrix u0, U1;         ///< u_star = u0 + U1 q_ddot
  AdaptiveLawDesign paper, matched;
  GiNaC::matrix matched_part, unmatched_part;  ///< Pi_G Phi^T beta, (I - Pi_G) Phi^T beta
  GiNaC::ex damping;            ///< y_d^T Kv y_d
  /// Standard loop on the true plant: d/dt H_d = -y_d^T Kv y_d - (M_d^-1 p)^T Phi^T beta.
  GiNaC::ex dHd_dt_standard;
  bool needs_acceleration = false;  ///< u* or a law depends on q_ddot

  // The true plant in Lagrangian form: mass q_ddot = G u + force.
  GiNaC::matrix momentum;       ///< p = M q_dot
  GiNaC::matrix momentum_rate;  ///< d/dt(M q_dot) = M q_ddot + M_dot q_dot
  GiNaC::matrix plant_mass;     ///< M + A(beta)
  GiNaC::matrix plant_force;    ///< -M_dot q_dot + 1/2 grad_q(q_dot^T M q_dot) - grad_q V - b(beta)

  const AdaptiveLawDesign& law(AdaptiveLaw which) const {
    return which == AdaptiveLaw::Paper ? paper : matched;
  }
};

/// Derives every law from the model (J2 must be set). Entries are simplified
/// with simplify_radicals so that they print readably and emit compactly.
ControlDesign derive_control(const SymbolicModel& model);

/// d/dt H_d* along the adaptive closed loop, derived from first principles
/// (chain rule on H_d* with the true plant's p_dot and the law's beta_hat_dot),
/// plus y_d^T Kv y_d: what the remainder formula of docs/mathematics.md §8 must equal.
GiNaC::ex derived_remainder(const SymbolicModel& model, const ControlDesign& design,
                            AdaptiveLaw law);

}  // namespace idapbc
