// The hand-written ball and beam step behind bench::step_hand.
#include "hand_ball_and_beam.hpp"
#include "step_variants.hpp"

namespace bench {

void step_hand(const double* q, const double* q_dot, const double* p, const double* beta_hat,
               const double* prm, double* out) {
  hand_ball_and_beam_formulas::adaptive_step_paper(q, q_dot, p, beta_hat, prm, out);
}

}  // namespace bench
