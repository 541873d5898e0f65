// One generated C++ controller behind bench::BENCH_STEP_FUNCTION. Compiled
// twice, against the header made with CSE and against the one made with
// --no-cse; both define the same inline functions in the same namespace, so
// the header goes into an unnamed namespace here: each object file keeps its
// own copy, and the linker cannot merge the two (an ODR violation otherwise).
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "step_variants.hpp"

#ifndef BENCH_STEP_FUNCTION
#error "compile with -DBENCH_STEP_FUNCTION=<name of the wrapper>"
#endif

namespace {
#include "ball_and_beam_controller.hpp"
}  // namespace

namespace bench {

void BENCH_STEP_FUNCTION(const double* q, const double* q_dot, const double* p,
                         const double* beta_hat, const double* prm, double* out) {
  namespace bb = idapbc::ball_and_beam;
  // As the generated runtime table does (params_from in <system>_system.cpp).
  bb::Params P;
  P.L = prm[0];
  P.g = prm[1];
  P.kp = prm[2];
  P.kv = prm[3];
  for (int i = 0; i < bb::k; ++i) P.gamma[i] = prm[4 + i];
  const bb::AdaptiveStep s =
      bb::adaptive_paper(Eigen::Map<const bb::VecN>(q), Eigen::Map<const bb::VecN>(q_dot),
                         Eigen::Map<const bb::VecN>(p), Eigen::Map<const bb::VecK>(beta_hat), P);
  bb::VecM::Map(out) = s.u0;
  bb::MatMN::Map(out + 1) = s.U1;
  bb::VecK::Map(out + 3) = s.b0;
  bb::MatKN::Map(out + 7) = s.B1;
}

}  // namespace bench
