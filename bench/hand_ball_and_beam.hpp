// The hot formulas of the ball and beam's adaptive IDA-PBC, derived and
// simplified by hand from docs/mathematics.md §7-§9 and §12. They are the baseline the
// generated code is benchmarked against, and the hand-written runtime fixture
// (tests/fixtures/hand_ball_and_beam.cpp) is built on them.
//
// Notation: D = L^2 + q1^2, s = sqrt(D). Then
//   M_d^-1 = [[sqrt2/s, -1/D], [-1/D, sqrt2/(s D)]]   (det M_d = D^2)
//   z      = q2 - asinh(q1/L)/sqrt2                   (the V_d shaping term)
// Arrays follow runtime/system_abi.h: prm = [L, g, kp, kv, gamma1..gamma4],
// matrices column-major.
#pragma once

#include <cmath>

namespace hand_ball_and_beam_formulas {

/// Indices into the flat parameter vector.
enum Prm { kL = 0, kGravity = 1, kKp = 2, kKv = 3, kGamma1 = 4 };

constexpr double kSqrt2 = 1.4142135623730951;

/// v = M_d(q)^-1 p (the passive output is y_d = v[1]).
inline void Md_inv_p(const double* q, const double* p, const double* prm, double* v) {
  const double D = prm[kL] * prm[kL] + q[0] * q[0];
  const double s = std::sqrt(D);
  v[0] = kSqrt2 * p[0] / s - p[1] / D;
  v[1] = -p[0] / D + kSqrt2 * p[1] / (s * D);
}

/// u_es = (G^T G)^-1 G^T (grad_q H - M_d M^-1 grad_q H_d + J2 M_d^-1 p), with
/// j = q1 p1 - sqrt2 q1 p2 / s. The p-quadratic terms of M_d M^-1 grad_q H_d
/// and of J2 M_d^-1 p partly cancel, which leaves the bracket below.
inline double energy_shaping(const double* q, const double* p, const double* prm) {
  const double g = prm[kGravity], kp = prm[kKp];
  const double D = prm[kL] * prm[kL] + q[0] * q[0];
  const double s = std::sqrt(D);
  const double z = q[1] - std::asinh(q[0] / prm[kL]) / kSqrt2;
  const double kinetic =
      q[0] * (p[0] * p[0] / (kSqrt2 * s) - p[0] * p[1] / D - p[1] * p[1] / (kSqrt2 * s * D));
  return g * q[0] * std::cos(q[1]) - kSqrt2 * g * s * std::sin(q[1]) - kp * s * z / kSqrt2 -
         kinetic;
}

/// Adaptive control u* = u_es + u_di + (G^T G)^-1 G^T Phi^T beta_hat, split as
/// u* = u0 + U1 q_ddot (U1: 1 x 2). Only Phi's beta4 q2_ddot term carries the
/// acceleration, so U1 = [0, beta_hat4].
inline void adaptive_control(const double* q, const double* q_dot, const double* p,
                             const double* beta_hat, const double* prm, double* u0,
                             double* U1) {
  double v[2];
  Md_inv_p(q, p, prm, v);
  const double matched_regressor = beta_hat[1] * q_dot[1] + beta_hat[2] * q[0] * std::cos(q[1]) +
                                   beta_hat[3] * q_dot[1];
  u0[0] = energy_shaping(q, p, prm) - prm[kKv] * v[1] + matched_regressor;
  U1[0] = 0;
  U1[1] = beta_hat[3];
}

/// The paper's law beta_hat_dot = -Gamma Phi M_d^-1 p, split as b0 + B1 q_ddot
/// (B1: 4 x 2, column-major; only the (beta4, q2_ddot) entry is nonzero).
inline void adaptive_law_paper(const double* q, const double* q_dot, const double* p,
                               const double* prm, double* b0, double* B1) {
  double v[2];
  Md_inv_p(q, p, prm, v);
  const double* gamma = prm + kGamma1;
  b0[0] = -gamma[0] * q_dot[0] * v[0];
  b0[1] = -gamma[1] * q_dot[1] * v[1];
  b0[2] = -gamma[2] * (std::sin(q[1]) * v[0] + q[0] * std::cos(q[1]) * v[1]);
  b0[3] = -gamma[3] * q_dot[1] * v[1];
  for (int i = 0; i < 8; ++i) B1[i] = 0;
  B1[1 * 4 + 3] = -gamma[3] * v[1];
}

/// The matched law beta_hat_dot = -Gamma Phi Pi_G M_d^-1 p with Pi_G = diag(0, 1):
/// the paper's law without the first (unmatched) component of M_d^-1 p.
inline void adaptive_law_matched(const double* q, const double* q_dot, const double* p,
                                 const double* prm, double* b0, double* B1) {
  double v[2];
  Md_inv_p(q, p, prm, v);
  const double* gamma = prm + kGamma1;
  b0[0] = 0;
  b0[1] = -gamma[1] * q_dot[1] * v[1];
  b0[2] = -gamma[2] * q[0] * std::cos(q[1]) * v[1];
  b0[3] = -gamma[3] * q_dot[1] * v[1];
  for (int i = 0; i < 8; ++i) B1[i] = 0;
  B1[1 * 4 + 3] = -gamma[3] * v[1];
}

/// u* and the paper's law in one pass, as a careful programmer would write the
/// controller's hot path: D, sqrt(D), 1/D, sin q2, cos q2 and M_d^-1 p computed
/// once, one division. Same outputs as adaptive_control() followed by
/// adaptive_law_paper(): out = [u0 (1), U1 (1 x 2), b0 (4), B1 (4 x 2,
/// column-major)], 15 doubles.
inline void adaptive_step_paper(const double* q, const double* q_dot, const double* p,
                                const double* beta_hat, const double* prm, double* out) {
  const double L = prm[kL], g = prm[kGravity], kp = prm[kKp], kv = prm[kKv];
  const double* gamma = prm + kGamma1;
  const double D = L * L + q[0] * q[0];
  const double s = std::sqrt(D);
  const double r = 1.0 / D;  // the only division
  const double w = s * r;    // 1/s
  const double sn = std::sin(q[1]), cs = std::cos(q[1]);
  // M_d^-1 p = [sqrt2 p1/s - p2/D, -p1/D + sqrt2 p2/(s D)].
  const double v0 = kSqrt2 * p[0] * w - p[1] * r;
  const double v1 = (kSqrt2 * p[1] * w - p[0]) * r;
  // u_es as in energy_shaping(), with 1/sqrt2 = sqrt2/2.
  const double z = q[1] - std::asinh(q[0] / L) * (0.5 * kSqrt2);
  const double kinetic =
      q[0] * ((p[0] * p[0] - p[1] * p[1] * r) * w * (0.5 * kSqrt2) - p[0] * p[1] * r);
  const double u_es = g * (q[0] * cs - kSqrt2 * s * sn) - kp * s * z * (0.5 * kSqrt2) - kinetic;
  out[0] = u_es - kv * v1 + (beta_hat[1] + beta_hat[3]) * q_dot[1] + beta_hat[2] * q[0] * cs;
  out[1] = 0;
  out[2] = beta_hat[3];
  out[3] = -gamma[0] * q_dot[0] * v0;
  out[4] = -gamma[1] * q_dot[1] * v1;
  out[5] = -gamma[2] * (sn * v0 + q[0] * cs * v1);
  out[6] = -gamma[3] * q_dot[1] * v1;
  for (int i = 7; i < 15; ++i) out[i] = 0;
  out[7 + 1 * 4 + 3] = -gamma[3] * v1;
}

}  // namespace hand_ball_and_beam_formulas
