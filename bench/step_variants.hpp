// The implementations of the ball and beam's adaptive step (u* and the
// adaptive law "paper", split affinely in q_ddot) that bench_controller times.
// Each lives in its own translation unit behind one out-of-line function with
// the runtime's calling convention (runtime/system_abi.h: flat double arrays,
// prm = [L, g, kp, kv, gamma1..gamma4]), so every variant pays the same call
// and conversion costs and none is inlined into the timing loop.
#pragma once

namespace bench {

/// Entries of `out`: u0 (1), U1 (1 x 2), b0 (4), B1 (4 x 2, column-major).
inline constexpr int kStepOutputs = 15;

using StepFunction = void (*)(const double* q, const double* q_dot, const double* p,
                              const double* beta_hat, const double* prm, double* out);

/// generated/ball_and_beam/ball_and_beam_controller.hpp (committed, with CSE).
void step_generated_cse(const double* q, const double* q_dot, const double* p,
                        const double* beta_hat, const double* prm, double* out);
/// The same header generated with --no-cse at build time.
void step_generated_no_cse(const double* q, const double* q_dot, const double* p,
                           const double* beta_hat, const double* prm, double* out);
/// generated/ball_and_beam/c/ball_and_beam_controller.c (C99 target, with CSE).
void step_generated_c(const double* q, const double* q_dot, const double* p,
                      const double* beta_hat, const double* prm, double* out);
/// bench/hand_ball_and_beam.hpp: adaptive_step_paper().
void step_hand(const double* q, const double* q_dot, const double* p, const double* beta_hat,
               const double* prm, double* out);

}  // namespace bench
