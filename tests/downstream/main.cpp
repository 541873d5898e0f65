// Calls the generated C++ controller (header-only, Eigen) at one state and
// prints u* and beta_hat_dot of the adaptive law "paper" with 17 digits, so
// the driver can compare them with the C99 program's output.
#include <cmath>
#include <cstdio>

#include "ball_and_beam_controller.hpp"

namespace bb = idapbc::ball_and_beam;

int main() {
  const bb::Params prm;
  // At the equilibrium q* = 0 at rest the controller must do nothing.
  const bb::VecN zero = bb::VecN::Zero();
  if (bb::u_standard(zero, zero, prm)[0] != 0.0) {
    std::fprintf(stderr, "u_standard(q*, 0) = %g, expected 0\n", bb::u_standard(zero, zero, prm)[0]);
    return 1;
  }
  const bb::VecN q(0.3, -0.2), q_dot(0.1, 0.4), q_ddot(-0.5, 0.25);
  const bb::VecK beta_hat(0.1, 0.2, 0.5, 0.25);
  const bb::VecN p = bb::momentum(q, q_dot, prm);
  const bb::AdaptiveStep step = bb::adaptive_paper(q, q_dot, p, beta_hat, prm);
  const double u = step.u0[0] + (step.U1 * q_ddot)[0];
  // The affine split and the direct function must agree.
  if (std::abs(u - bb::u_star(q, q_dot, q_ddot, p, beta_hat, prm)[0]) > 1e-12 * (1 + std::abs(u))) {
    std::fprintf(stderr, "u0 + U1 q_ddot differs from u_star\n");
    return 1;
  }
  const bb::VecK rate = step.b0 + step.B1 * q_ddot;
  std::printf("u* = %.17g\n", u);
  for (int i = 0; i < bb::k; ++i) std::printf("beta_hat_dot[%d] = %.17g\n", i, rate[i]);
  return 0;
}
