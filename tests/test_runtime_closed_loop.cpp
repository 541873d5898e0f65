// The closed loop of runtime/closed_loop.hpp on the hand-written ball and
// beam: the algebraic loop is solved exactly, a singular loop is reported and
// not integrated, and along whole trajectories the energy balance of
// docs/mathematics.md §8 holds (standard loop on the nominal plant: d/dt H_d =
// -y_d^T Kv y_d; adaptive loop on any plant: measured d/dt H_d* = the
// predicted remainder).
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "closed_loop.hpp"
#include "fixtures/hand_ball_and_beam.hpp"
#include "integrate.hpp"
#include "run_setup.hpp"
#include "simulate.hpp"

namespace {

using namespace idapbc::runtime;

const idapbc_system& sys() { return *hand_ball_and_beam(); }

RunSetup case_setup(int index) { return scenario_setup(sys(), index); }

// The kv of a setup (prm = [L, g, kp, kv, gamma1..4]).
double kv_of(const RunSetup& s) { return s.prm[3]; }

}  // namespace

TEST_CASE("the algebraic loop is solved exactly: M_true q_ddot = G (u0 + U1 q_ddot) + f") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int law : {IDAPBC_LAW_PAPER, IDAPBC_LAW_MATCHED})
    for (int trial = 0; trial < 100; ++trial) {
      RunSetup setup = case_setup(trial % 3);
      setup.law = law;
      for (double& b : setup.beta_true) b = 0.3 + 0.25 * U(rng);
      ClosedLoop loop(sys(), setup, Controller::Adaptive);
      const double x[8] = {2 * U(rng), 1.2 * U(rng), U(rng), U(rng),
                           0.2 + 0.1 * U(rng), 0.2 + 0.1 * U(rng), 0.2 + 0.1 * U(rng),
                           0.1 + 0.05 * U(rng)};
      const LoopEvaluation e = loop.evaluate(0, x);

      // Re-derive the plant's acceleration from the applied u, without the loop.
      Eigen::Matrix2d mass;
      Eigen::Vector2d f, G;
      sys().plant(x, x + 2, setup.beta_true.data(), setup.prm.data(), mass.data(), f.data(),
                  G.data());
      const Eigen::Vector2d residual = mass * e.q_ddot - G * e.action.u[0] - f;
      INFO("trial " << trial << " law " << law_name(law));
      CHECK(residual.norm() <= 1e-10 * (1 + f.norm() + std::abs(e.action.u[0])));

      // And the applied u and beta_hat_dot are the controller's at that q_ddot.
      double u0, U1[2], b0[4], B1[8];
      sys().adaptive(law, x, x + 2, e.p.data(), x + 4, setup.prm.data(), &u0, U1, b0, B1);
      CHECK(e.action.u[0] == Approx(u0 + U1[0] * e.q_ddot[0] + U1[1] * e.q_ddot[1]));
      for (int i = 0; i < 4; ++i)
        CHECK(e.action.beta_hat_dot[i] ==
              Approx(b0[i] + B1[i] * e.q_ddot[0] + B1[4 + i] * e.q_ddot[1]).margin(1e-12));
    }
}

TEST_CASE("a singular loop matrix is reported with the time and state, not integrated") {
  // docs/mathematics.md §12: the loop coefficient is L^2 + q1^2 + beta4 - beta_hat4; case 1
  // starts at q1 = 0 with beta_hat4 = 0.25 = L^2, so beta4 = 0 makes it zero.
  RunSetup setup = case_setup(0);
  setup.beta_true = {0, 0, 0, 0};
  ClosedLoop loop(sys(), setup, Controller::Adaptive);
  const std::vector<double> x0 = loop.initial_state();
  try {
    loop.evaluate(0, x0.data());
    FAIL("a singular loop was solved");
  } catch (const SimulationFailure& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("singular") && Catch::Contains("t = 0") &&
                         Catch::Contains("beta4_hat = 0.25") && Catch::Contains("q2 = 1.6"));
  }

  const RunResult run = simulate(sys(), setup, Controller::Adaptive, IntegrationOptions{});
  CHECK(run.integration.failed);
  CHECK(run.integration.trajectory.rows() == 0);
  CHECK_THAT(run.integration.failure, Catch::Contains("loop matrix"));

  // Near-singular but regular: beta4 = 1e-3 makes the loop coefficient 1e-3
  // against entries of order 1; it integrates, and its first control is large
  // (docs/mathematics.md §12: "with small beta4 its first control values are large").
  setup.beta_true = {0.2, 0.4, 0.3, 1e-3};
  setup.t_end = 0.05;
  const RunResult small = simulate(sys(), setup, Controller::Adaptive, IntegrationOptions{});
  CHECK_FALSE(small.integration.failed);
  setup.beta_true[3] = 0.05;
  const RunResult normal = simulate(sys(), setup, Controller::Adaptive, IntegrationOptions{});
  const int u = RowLayout(sys()).u(0);
  CHECK(std::abs(small.integration.trajectory(0, u)) >
        5 * std::abs(normal.integration.trajectory(0, u)));

  // The standard controller has no loop: the same plant integrates.
  setup.beta_true = {0, 0, 0, 0};
  CHECK_FALSE(simulate(sys(), setup, Controller::Standard, IntegrationOptions{}).integration.failed);
}

TEST_CASE("beta_true = 0, standard: H_d never increases and d/dt H_d = -y_d^T Kv y_d") {
  for (int index : {0, 1, 2}) {
    RunSetup setup = case_setup(index);
    setup.beta_true = {0, 0, 0, 0};
    setup.t_end = 30;
    const RunResult run = simulate(sys(), setup, Controller::Standard, IntegrationOptions{});
    INFO(setup.scenario);
    REQUIRE_FALSE(run.integration.failed);
    const Trajectory& tr = run.integration.trajectory;
    const RowLayout& l = tr.layout();
    const double kv = kv_of(setup);
    const double H0 = tr(0, l.H_d());
    double worst_rise = 0, worst_rate = 0, scale = 0;
    for (std::size_t r = 0; r < tr.rows(); ++r) {
      if (r > 0) worst_rise = std::max(worst_rise, tr(r, l.H_d()) - tr(r - 1, l.H_d()));
      const double y = tr(r, l.y_d(0));
      const double expected = -kv * y * y;
      worst_rate = std::max(worst_rate, std::abs(tr(r, l.dHd_star_dt_measured()) - expected));
      scale = std::max(scale, std::abs(expected));
    }
    // rtol 1e-9 on states of order 1 (and q1 up to ~150): H_d moves by far
    // less than 1e-6 of its initial value per step from integration error.
    CHECK(worst_rise <= 1e-7 * H0);
    CHECK(worst_rate <= 1e-8 * scale);
    CHECK(tr(tr.rows() - 1, l.H_d()) < H0);
  }
}

TEST_CASE("adaptive, any beta_true: measured d/dt H_d* equals the predicted remainder") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(0, 1);
  for (int law : {IDAPBC_LAW_PAPER, IDAPBC_LAW_MATCHED})
    for (int draw = 0; draw < 3; ++draw) {
      RunSetup setup = case_setup(draw);
      setup.law = law;
      // beta4 > 0 keeps case 1/2's loop coefficient (= beta4 at t = 0) away from 0.
      setup.beta_true = {U(rng), U(rng), U(rng), 0.05 + 0.5 * U(rng)};
      setup.t_end = 10;
      const RunResult run = simulate(sys(), setup, Controller::Adaptive, IntegrationOptions{});
      INFO(setup.scenario << " law " << law_name(law) << " beta4 " << setup.beta_true[3]);
      REQUIRE_FALSE(run.integration.failed);
      const Trajectory& tr = run.integration.trajectory;
      const RowLayout& l = tr.layout();
      double worst = 0, scale = 0, largest_rate = -1e300;
      for (std::size_t r = 0; r < tr.rows(); ++r) {
        const double measured = tr(r, l.dHd_star_dt_measured());
        const double predicted = tr(r, l.dHd_star_dt_predicted());
        worst = std::max(worst, std::abs(measured - predicted));
        scale = std::max(scale, std::abs(predicted));
        largest_rate = std::max(largest_rate, measured);
      }
      CHECK(worst <= 1e-8 * scale);
      CHECK(run.metrics.max_dHd_star_dt == Approx(largest_rate));
    }
}

TEST_CASE("the matched law with the true beta cancels the cross terms only up to the unmatched part") {
  // With beta_hat = beta held by gamma -> 0 the adaptive loop is the standard
  // loop plus the matched compensation; its remainder is then
  // -(M_d^-1 p)^T (I - Pi_G) Phi^T beta, which is not zero for ball and beam:
  // the measured d/dt H_d* is not -y_d^T Kv y_d everywhere.
  RunSetup setup = case_setup(1);
  setup.law = IDAPBC_LAW_MATCHED;
  setup.beta_hat0 = setup.beta_true;
  for (int i = 0; i < 4; ++i) setup.prm[gamma_index(sys(), i)] = 1e-12;
  setup.t_end = 5;
  const RunResult run = simulate(sys(), setup, Controller::Adaptive, IntegrationOptions{});
  REQUIRE_FALSE(run.integration.failed);
  const Trajectory& tr = run.integration.trajectory;
  const RowLayout& l = tr.layout();
  double largest_gap = 0;
  for (std::size_t r = 0; r < tr.rows(); ++r) {
    const double y = tr(r, l.y_d(0));
    largest_gap = std::max(largest_gap,
                           std::abs(tr(r, l.dHd_star_dt_measured()) + kv_of(setup) * y * y));
  }
  CHECK(largest_gap > 1e-3);
}
