// The committed generated/ball_and_beam code, compiled here with -Werror
// (C++ and C99), against GiNaC's evaluation of the expressions it came from,
// and against the physics it must implement.
#include <Eigen/Dense>

#include "ball_and_beam_controller.h"
#include "ball_and_beam_controller.hpp"
#include "ball_and_beam_plant.hpp"
#include "check/verification.hpp"
#include "codegen/function_table.hpp"
#include "generated_agreement.hpp"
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
  const SymbolicModel& s = v.model;
  std::mt19937_64 rng(7);
  const bb::Params prm;
  const bb::VecK no_beta = bb::VecK::Zero();
  for (int n = 0; n < 100; ++n) {
    const agreement::Point x = agreement::random_point(s, rng);
    const bb::VecN q = agreement::vec<bb::VecN>(x.q), p = agreement::vec<bb::VecN>(x.p);
    // The nominal plant driven by u = u_es + u_di.
    const bb::plant::Dynamics nominal = bb::plant::dynamics(q, bb::VecN::Zero(), no_beta, prm);
    const bb::VecN q_dot = nominal.mass.lu().solve(p);
    const bb::plant::Dynamics d = bb::plant::dynamics(q, q_dot, no_beta, prm);
    const bb::VecN q_ddot = d.mass.lu().solve(d.G * bb::u_standard(q, p, prm) + d.force);
    const bb::VecN p_dot = bb::plant::momentum_rate(q, q_dot, q_ddot, prm);
    // Target: p_dot = -M_d M^-1 grad_q H_d + (J2 - G Kv G^T) M_d^-1 p, with M_d
    // and J2 evaluated by GiNaC.
    const bb::Energy e = bb::energy(q, p, prm);
    const Eigen::MatrixXd Md = to_eigen(s.M_d, x.values);
    const Eigen::MatrixXd J2 = to_eigen(s.J2, x.values);
    const Eigen::MatrixXd Kv = to_eigen(s.Kv, x.values);
    const Eigen::VectorXd target =
        -Md * d.mass.lu().solve(e.grad_q_Hd) + (J2 - d.G * Kv * d.G.transpose()) * e.Md_inv_p;
    INFO("q = " << q.transpose() << ", p = " << p.transpose());
    CHECK((p_dot - target).norm() <= 1e-9 * (1 + target.norm()));
    CHECK((q_dot - d.mass.lu().solve(Md * e.Md_inv_p)).norm() <= 1e-12 * (1 + q_dot.norm()));
  }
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
