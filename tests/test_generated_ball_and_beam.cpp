// The committed generated/ball_and_beam code, compiled here with -Werror
// (C++ and C99), against GiNaC's evaluation of the expressions it came from,
// and against the physics it must implement.
#include <Eigen/Dense>

#include "ball_and_beam_controller.h"
#include "ball_and_beam_controller.hpp"
#include "ball_and_beam_jacobian.hpp"
#include "ball_and_beam_plant.hpp"
#include "check/verification.hpp"
#include "codegen/function_table.hpp"
#include "generated_agreement.hpp"
#include "jacobian_agreement.hpp"
#include "spec/spec_loader.hpp"

using namespace idapbc;
namespace bb = idapbc::ball_and_beam;

namespace {

const Verification& verified() {
  static const Spec spec = load_spec(std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml");
  static const Verification v = verify(spec);
  return v;
}

}  // namespace

TEST_CASE("ball and beam C++ target agrees with GiNaC at 100 points", "[generated][agreement]") {
  const Verification& v = verified();
  REQUIRE(v.report.passed());
  agreement::require_agreement(function_table(v), v.model, AGREEMENT_CPP_IMPLS(bb), 100);
}

TEST_CASE("ball and beam C99 target agrees with GiNaC at 100 points", "[generated][agreement]") {
  const Verification& v = verified();
  agreement::require_agreement(function_table(v), v.model,
                               AGREEMENT_C_IMPLS(ball_and_beam, 2, 1, 4), 100);
}

TEST_CASE("nominal closed loop equals the target port-Hamiltonian dynamics", "[generated][physics]") {
  const Verification& v = verified();
  agreement::require_target_dynamics(v.model, bb::Params{}, &bb::plant::dynamics,
                                     &bb::plant::momentum_rate, &bb::u_standard, &bb::energy);
}

TEST_CASE("the affine split reproduces u* and beta_hat_dot for random q_ddot",
          "[generated][split]") {
  const Verification& v = verified();
  std::mt19937_64 rng(11);
  const bb::Params prm;
  for (int n = 0; n < 100; ++n) {
    const agreement::Point x = agreement::random_point(v.model, rng);
    const bb::VecN q = agreement::vec<bb::VecN>(x.q), q_dot = agreement::vec<bb::VecN>(x.q_dot);
    const bb::VecN q_ddot = agreement::vec<bb::VecN>(x.q_ddot), p = agreement::vec<bb::VecN>(x.p);
    const bb::VecK beta_hat = agreement::vec<bb::VecK>(x.beta_hat);
    const bb::AdaptiveStep paper = bb::adaptive_paper(q, q_dot, p, beta_hat, prm);
    const bb::AdaptiveStep matched = bb::adaptive_matched(q, q_dot, p, beta_hat, prm);
    const bb::VecM u = bb::u_star(q, q_dot, q_ddot, p, beta_hat, prm);
    CHECK((paper.u0 + paper.U1 * q_ddot - u).norm() <= 1e-12 * (1 + u.norm()));
    CHECK((matched.u0 + matched.U1 * q_ddot - u).norm() <= 1e-12 * (1 + u.norm()));
    const bb::VecK bp = bb::beta_hat_dot_paper(q, q_dot, q_ddot, p, prm);
    const bb::VecK bm = bb::beta_hat_dot_matched(q, q_dot, q_ddot, p, prm);
    CHECK((paper.b0 + paper.B1 * q_ddot - bp).norm() <= 1e-12 * (1 + bp.norm()));
    CHECK((matched.b0 + matched.B1 * q_ddot - bm).norm() <= 1e-12 * (1 + bm.norm()));
    // u* - u_standard is exactly the compensation of the matched part.
    const bb::VecM c = bb::compensation(q, q_dot, q_ddot, beta_hat, prm);
    CHECK((u - bb::u_standard(q, p, prm) - c).norm() <= 1e-12 * (1 + u.norm()));
  }
}

TEST_CASE("ball and beam Jacobian pieces agree with GiNaC at 20 points", "[generated][jacobian]") {
  const Verification& v = verified();
  REQUIRE(v.report.passed());
  agreement::require_agreement(jacobian_table(v), v.model, JACOBIAN_CPP_IMPLS(bb), 20);
}
