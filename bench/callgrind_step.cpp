// A fixed workload for bench/callgrind_step.sh: `callgrind_step VARIANT N`
// calls one ball and beam step (bench/step_variants.hpp) N times, cycling
// through 64 fixed states (the same for every variant), and prints a
// checksum of the outputs so that no call can be optimized away. The
// instructions are counted by valgrind's callgrind inside the step function
// only (--toggle-collect), so the driver's own loop is not part of them.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "step_variants.hpp"

#ifdef CALLGRIND_STEP_PREPARED
#include <Eigen/Core>
#include <array>

#include "ball_and_beam_controller.hpp"
#endif

namespace {

#ifdef CALLGRIND_STEP_PREPARED
namespace bb = idapbc::ball_and_beam;

/// The generated step as firmware calls it: Params filled once, outside the
/// loop, instead of from the flat array at every call (what the runtime's
/// calling convention, and so bench::step_generated_cse, does).
__attribute__((noinline)) void step_generated_prepared(const double* q, const double* q_dot,
                                                       const double* p, const double* beta_hat,
                                                       const bb::Params& P, double* out) {
  const bb::AdaptiveStep s =
      bb::adaptive_paper(Eigen::Map<const bb::VecN>(q), Eigen::Map<const bb::VecN>(q_dot),
                         Eigen::Map<const bb::VecN>(p), Eigen::Map<const bb::VecK>(beta_hat), P);
  bb::VecM::Map(out) = s.u0;
  bb::MatMN::Map(out + 1) = s.U1;
  bb::VecK::Map(out + 3) = s.b0;
  bb::MatKN::Map(out + 7) = s.B1;
}
#endif

/// States in the spec's domain (|q1| <= 20, |q2| <= pi), velocities and
/// momenta in [-2, 2], estimates near the paper's initial ones, from a
/// fixed linear congruential sequence (no library generator: the same
/// numbers with every standard library).
struct State {
  double q[2], q_dot[2], p[2], beta_hat[4];
};

double next_unit(unsigned long long& x) {  // in [-1, 1)
  x = x * 6364136223846793005ull + 1442695040888963407ull;
  return static_cast<double>(x >> 11) / 4503599627370496.0 - 1.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: callgrind_step generated|generated_c|generated_prepared|hand CALLS\n");
    return 2;
  }
  bench::StepFunction step = nullptr;
  bool prepared = false;
#ifdef CALLGRIND_STEP_PREPARED
  prepared = std::strcmp(argv[1], "generated_prepared") == 0;
#endif
  if (std::strcmp(argv[1], "generated") == 0) step = bench::step_generated_cse;
  if (std::strcmp(argv[1], "generated_c") == 0) step = bench::step_generated_c;
  if (std::strcmp(argv[1], "hand") == 0) step = bench::step_hand;
  const long calls = std::atol(argv[2]);
  if ((step == nullptr && !prepared) || calls <= 0) {
    std::fprintf(stderr, "callgrind_step: unknown variant '%s' or bad count '%s'\n", argv[1], argv[2]);
    return 2;
  }
  State states[64];
  unsigned long long seed = 2026;
  for (State& s : states) {
    s.q[0] = 20 * next_unit(seed);
    s.q[1] = 3.14 * next_unit(seed);
    for (double& v : s.q_dot) v = 2 * next_unit(seed);
    for (double& v : s.p) v = 2 * next_unit(seed);
    for (double& b : s.beta_hat) b = 0.3 + 0.2 * next_unit(seed);
  }
  const double prm[8] = {0.5, 9.81, 1, 20, 0.001, 0.1, 0.5, 0.01};  // the spec's defaults
  double out[bench::kStepOutputs];
  double checksum = 0;
#ifdef CALLGRIND_STEP_PREPARED
  bb::Params P;
  P.L = prm[0];
  P.g = prm[1];
  P.kp = prm[2];
  P.kv = prm[3];
  for (int i = 0; i < bb::k; ++i) P.gamma[i] = prm[4 + i];
#endif
  for (long i = 0; i < calls; ++i) {
    const State& s = states[i % 64];
#ifdef CALLGRIND_STEP_PREPARED
    if (prepared) {
      step_generated_prepared(s.q, s.q_dot, s.p, s.beta_hat, P, out);
      for (double x : out) checksum += x;
      continue;
    }
#endif
    step(s.q, s.q_dot, s.p, s.beta_hat, prm, out);
    for (double x : out) checksum += x;
  }
  std::printf("%s: %ld calls, checksum %.17g\n", argv[1], calls, checksum);
  return std::isfinite(checksum) ? 0 : 1;
}
