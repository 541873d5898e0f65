// The generated C99 controller behind bench::step_generated_c.
#include "ball_and_beam_controller.h"
#include "step_variants.hpp"

namespace bench {

void step_generated_c(const double* q, const double* q_dot, const double* p,
                      const double* beta_hat, const double* prm, double* out) {
  ball_and_beam_params P;
  P.L = prm[0];
  P.g = prm[1];
  P.kp = prm[2];
  P.kv = prm[3];
  for (int i = 0; i < BALL_AND_BEAM_K; ++i) P.gamma[i] = prm[4 + i];
  ball_and_beam_adaptive_paper(q, q_dot, p, beta_hat, &P, out, out + 1, out + 3, out + 7);
}

}  // namespace bench
