/* Calls the generated C99 controller at the state of main.cpp and prints the
 * same quantities, so the driver can check both targets agree. */
#include <stdio.h>

#include "ball_and_beam_controller.h"

int main(void) {
  const ball_and_beam_params prm = ball_and_beam_default_params();
  const double q[2] = {0.3, -0.2}, q_dot[2] = {0.1, 0.4}, q_ddot[2] = {-0.5, 0.25};
  const double beta_hat[4] = {0.1, 0.2, 0.5, 0.25};
  double p[2], u0[1], U1[2], b0[4], B1[8], u;
  int i, j;
  ball_and_beam_momentum(q, q_dot, &prm, p);
  ball_and_beam_adaptive_paper(q, q_dot, p, beta_hat, &prm, u0, U1, b0, B1);
  /* U1 is 1 x 2 and B1 4 x 2, column-major. */
  u = u0[0] + U1[0] * q_ddot[0] + U1[1] * q_ddot[1];
  printf("u* = %.17g\n", u);
  for (i = 0; i < BALL_AND_BEAM_K; ++i) {
    double rate = b0[i];
    for (j = 0; j < BALL_AND_BEAM_N; ++j) rate += B1[i + j * BALL_AND_BEAM_K] * q_ddot[j];
    printf("beta_hat_dot[%d] = %.17g\n", i, rate);
  }
  return 0;
}
