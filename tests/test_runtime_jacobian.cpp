// The closed loop's Jacobian (runtime/loop_jacobian.*, docs/mathematics.md
// §13) of every shipped system and controller against central finite
// differences of the right-hand side at seeded random states, continuous and
// under a held action; and the finite-difference fallback of a table without
// generated derivatives.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <random>
#include <string>
#include <vector>

#include "builtin_systems.hpp"
#include "fixtures/hand_ball_and_beam.hpp"
#include "loop_jacobian.hpp"
#include "run_setup.hpp"

namespace {

using namespace idapbc::runtime;

struct Variant {
  Controller controller;
  int law;
  const char* name;
};
constexpr Variant kVariants[] = {{Controller::Standard, IDAPBC_LAW_PAPER, "standard"},
                                 {Controller::Adaptive, IDAPBC_LAW_PAPER, "adaptive paper"},
                                 {Controller::Adaptive, IDAPBC_LAW_MATCHED, "adaptive matched"}};

/// A seeded state: q inside the domain box (away from its edges), q_dot and
/// beta_hat in [-1, 1].
std::vector<double> random_state(const idapbc_system& sys, std::mt19937_64& rng) {
  std::vector<double> x;
  for (int i = 0; i < sys.n; ++i) {
    const double lo = sys.domain_lo[i], hi = sys.domain_hi[i], pad = 0.1 * (hi - lo);
    x.push_back(std::uniform_real_distribution<double>(lo + pad, hi - pad)(rng));
  }
  for (int i = 0; i < sys.n + sys.k; ++i)
    x.push_back(std::uniform_real_distribution<double>(-1, 1)(rng));
  return x;
}

/// |analytic - numeric| <= 1e-6 of the largest entry of the row (the rows
/// have their own units), or of 1e-6 where a row is zero.
void require_close(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric) {
  for (Eigen::Index i = 0; i < analytic.rows(); ++i) {
    const double scale = std::max(numeric.row(i).cwiseAbs().maxCoeff(), 1e-6);
    for (Eigen::Index j = 0; j < analytic.cols(); ++j) {
      INFO("entry (" << i << ", " << j << "): generated " << analytic(i, j)
                     << ", finite differences " << numeric(i, j));
      REQUIRE(std::abs(analytic(i, j) - numeric(i, j)) <= 1e-6 * scale);
    }
  }
}

}  // namespace

TEST_CASE("the generated Jacobian equals finite differences for every shipped system",
          "[jacobian]") {
  std::mt19937_64 rng(20261219);
  for (idapbc_system_fn entry : idapbc::builtin_systems()) {
    const idapbc_system& sys = *entry();
    INFO("system " << sys.name);
    REQUIRE(sys.plant_jacobian);
    REQUIRE(sys.standard_jacobian);
    REQUIRE(sys.adaptive_jacobian);
    RunSetup setup = scenario_setup(sys, 0);
    for (const Variant& v : kVariants) {
      INFO(v.name);
      setup.law = v.law;
      ClosedLoop loop(sys, setup, v.controller);
      LoopJacobian jacobian(loop);
      REQUIRE(jacobian.analytic());
      int points = 0;
      for (int attempt = 0; attempt < 200 && points < 20; ++attempt) {
        const std::vector<double> x = random_state(sys, rng);
        INFO("state " << loop.describe_state(x.data()));
        Eigen::MatrixXd analytic;
        try {
          analytic = jacobian.continuous(0, x.data());
        } catch (const SimulationFailure&) {
          continue;  // a singular loop matrix at this state
        }
        require_close(analytic, jacobian.finite_difference(0, x.data()));
        // Under the action held from another state: the plant's part alone.
        const std::vector<double> y = random_state(sys, rng);
        const ControlAction held = loop.evaluate(0, y.data()).action;
        require_close(jacobian.held(0, x.data(), held),
                      jacobian.finite_difference(0, x.data(), &held));
        ++points;
      }
      CHECK(points == 20);
    }
  }
}

TEST_CASE("a table without derivatives gets finite differences", "[jacobian]") {
  const idapbc_system& sys = *hand_ball_and_beam();
  REQUIRE_FALSE(sys.plant_jacobian);
  const RunSetup setup = scenario_setup(sys, 0);
  ClosedLoop loop(sys, setup, Controller::Adaptive);
  LoopJacobian jacobian(loop);
  CHECK_FALSE(jacobian.analytic());
  const std::vector<double> x = loop.initial_state();
  const Eigen::MatrixXd J = jacobian.continuous(0, x.data());
  // d q/dt = q_dot exactly, and the rest is not zero.
  CHECK(J.block(0, sys.n, sys.n, sys.n).isIdentity(1e-8));
  CHECK(J.bottomRows(sys.n + sys.k).norm() > 0);
  CHECK(jacobian.evaluations() == 1);
}
