// Whole runs of the paper's cases 1-3 (hand-written ball and beam table)
// against what the mathematics predicts, and the sampled-data mode against
// the continuous one.
//
// Prediction for the 100 s runs. With the estimates held at their final
// values beta_hat (zero compensation for the standard controller), the closed
// loop at rest (q_dot = 0) has, from the plant's first row, (g + beta3) sin q2
// = 0, so q2 = 0, and from the second row
//     (beta3 - beta_hat3) q1 = kp/2 asinh(q1/L) sqrt(L^2 + q1^2).
// The right side over q1 is >= kp/2 with equality only at q1 = 0, so when
// beta3 - beta_hat3 < kp/2 the origin is the only equilibrium. Its
// linearization (derived below from the M, M_d, V_d, Phi of docs/mathematics.md §12, not from the
// table's code) has a slowest eigenvalue sigma, and a run that has reached the
// linear regime decays like exp(sigma t). Several cases do not settle within
// 100 s because sigma is small (case 1: about -0.0025 1/s, a time constant of
// minutes), so the test continues each run from its final state and checks
// the decay rate of the tail against sigma.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <limits>

#include "fixtures/hand_ball_and_beam.hpp"
#include "integrate.hpp"
#include "run_setup.hpp"
#include "simulate.hpp"

namespace {

using namespace idapbc::runtime;
using Eigen::Matrix2d;
using Eigen::Matrix4d;
using Eigen::Vector2d;
using Eigen::Vector4d;

const idapbc_system& sys() { return *hand_ball_and_beam(); }

/// The closed loop linearized at the origin, state (q, q_dot), estimates held.
/// Standard IDA-PBC turns the nominal plant into the target
///   p_dot = -M_d M^-1 grad_q H_d + (J2 - G Kv G^T) M_d^-1 p,
/// whose linear part at 0 (J2 M_d^-1 p is quadratic) is, with p = M0 q_dot,
///   M0 q_ddot = -M_d0 M0^-1 K q - G Kv G^T M_d0^-1 M0 q_dot,  K = Hess V_d(0).
/// The true plant subtracts the linear part of Phi^T beta,
///   [beta3 q2 + beta1 q1_dot; beta4 (q2_ddot + q2_dot) + beta3 q1 + beta2 q2_dot],
/// and the adaptive controller adds back its second row with beta_hat.
Matrix4d linearization(const RunSetup& s, const Vector4d& beta_hat) {
  const double L = s.prm[0], g = s.prm[1], kp = s.prm[2], kv = s.prm[3];
  const Vector4d b(s.beta_true.data());
  const Vector4d d = b - beta_hat;
  const double a = 1 / (std::sqrt(2.0) * L);  // d/dq1 of asinh(q1/L)/sqrt(2) at 0
  Matrix2d K;
  K << kp * a * a, -kp * a, -kp * a, kp + g;
  const Matrix2d M0 = Vector2d(1, L * L).asDiagonal();
  Matrix2d Md0;
  Md0 << std::sqrt(2.0) * L, L * L, L * L, std::sqrt(2.0) * L * L * L;
  const Vector2d G(0, 1);

  Matrix2d mass = M0;
  mass(1, 1) += d[3];
  Matrix2d stiffness = Md0 * M0.inverse() * K;
  stiffness(0, 1) += b[2];
  stiffness(1, 0) += d[2];
  Matrix2d damping = G * kv * G.transpose() * Md0.inverse() * M0;
  damping(0, 0) += b[0];
  damping(1, 1) += d[3] + d[1];

  Matrix4d A = Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = -mass.inverse() * stiffness;
  A.bottomRightCorner<2, 2>() = -mass.inverse() * damping;
  return A;
}

std::complex<double> slowest_eigenvalue(const Matrix4d& A) {
  const Eigen::Vector4cd ev = A.eigenvalues();
  std::complex<double> slowest = ev[0];
  for (int i = 1; i < 4; ++i)
    if (ev[i].real() > slowest.real()) slowest = ev[i];
  return slowest;
}

Vector4d final_estimates(const RunResult& run, Controller c) {
  if (c == Controller::Standard) return Vector4d::Zero();  // no compensation
  const Trajectory& tr = run.integration.trajectory;
  Vector4d b;
  for (int i = 0; i < 4; ++i) b[i] = tr(tr.rows() - 1, tr.layout().beta_hat(i));
  return b;
}

// max over rows with t in [t0, t1] of |q1| + |q2|.
double amplitude(const Trajectory& tr, double t0, double t1) {
  double a = 0;
  for (std::size_t r = 0; r < tr.rows(); ++r)
    if (tr(r, 0) >= t0 && tr(r, 0) <= t1)
      a = std::max(a, std::abs(tr(r, tr.layout().q(0))) + std::abs(tr(r, tr.layout().q(1))));
  return a;
}

}  // namespace

TEST_CASE("cases 1-3, both controllers, default beta_true: unique equilibrium, tail decays at the "
          "slowest linearized rate") {
  for (int index : {0, 1, 2}) {
    const RunSetup setup = scenario_setup(sys(), index);
    const double kp = setup.prm[2];
    for (Controller c : {Controller::Adaptive, Controller::Standard}) {
      INFO(setup.scenario << " " << controller_name(c));
      const RunResult run = simulate(sys(), setup, c, IntegrationOptions{});
      REQUIRE_FALSE(run.integration.failed);
      REQUIRE(run.integration.trajectory.rows() == 10001);
      const Trajectory& tr = run.integration.trajectory;
      const std::size_t last = tr.rows() - 1;

      // Continue from where the run ended, estimates and all.
      RunSetup tail = setup;
      for (int i = 0; i < 2; ++i) {
        tail.q0[i] = tr(last, tr.layout().q(i));
        tail.q_dot0[i] = tr(last, tr.layout().q_dot(i));
      }
      for (int i = 0; i < 4; ++i) tail.beta_hat0[i] = tr(last, tr.layout().beta_hat(i));
      const Vector4d beta_hat = final_estimates(run, c);
      REQUIRE(setup.beta_true[2] - beta_hat[2] < kp / 2);  // origin: the only equilibrium
      const std::complex<double> sigma = slowest_eigenvalue(linearization(setup, beta_hat));
      REQUIRE(sigma.real() < 0);

      // Long enough to forget the nonlinear start (two thirds) and to see the
      // slow mode decay by e^2 over the last third; windows cover a period.
      tail.t_end = 6 / -sigma.real();
      IntegrationOptions coarse;
      coarse.dt = std::min(0.5, tail.t_end / 2000);
      const RunResult continued = simulate(sys(), tail, c, coarse);
      REQUIRE_FALSE(continued.integration.failed);
      const Trajectory& ct = continued.integration.trajectory;
      const double period = sigma.imag() != 0 ? 2 * M_PI / std::abs(sigma.imag()) : 0;
      const double window = std::max(1.5 * period, 10 * coarse.dt);
      const double t1 = 4 / -sigma.real(), t2 = tail.t_end;
      const double rate =
          std::log(amplitude(ct, t2 - window, t2) / amplitude(ct, t1 - window, t1)) / (t2 - t1);
      // The held-estimate prediction is checked at the tail's final estimates.
      const double sigma_end =
          slowest_eigenvalue(linearization(setup, final_estimates(continued, c))).real();
      CHECK(rate == Approx(sigma_end).epsilon(0.1));

      const RunMetrics& m = run.metrics;
      std::cout << setup.scenario << " " << controller_name(c) << ": 2% settling q1 "
                << m.coordinates[0].settling.time << " s, q2 " << m.coordinates[1].settling.time
                << " s, |q(100)| " << m.final_error << "; slowest eigenvalue " << sigma
                << " 1/s, measured tail rate " << rate << " 1/s\n";
    }
  }
}

TEST_CASE("sampled-data control at 1 kHz is close to continuous control, error O(1/rate)") {
  RunSetup setup = scenario_setup(sys(), 1);  // case 2: the fastest motions
  setup.t_end = 20;
  for (Controller c : {Controller::Adaptive, Controller::Standard}) {
    INFO(controller_name(c));
    const RunResult continuous = simulate(sys(), setup, c, IntegrationOptions{});
    IntegrationOptions at_1k, at_2k;
    at_1k.rate_hz = 1000;
    at_2k.rate_hz = 2000;
    const RunResult sampled_1k = simulate(sys(), setup, c, at_1k);
    const RunResult sampled_2k = simulate(sys(), setup, c, at_2k);
    REQUIRE_FALSE(continuous.integration.failed);
    REQUIRE_FALSE(sampled_1k.integration.failed);
    REQUIRE_FALSE(sampled_2k.integration.failed);
    const Trajectory& a = continuous.integration.trajectory;
    REQUIRE(sampled_1k.integration.trajectory.rows() == a.rows());
    REQUIRE(sampled_2k.integration.trajectory.rows() == a.rows());

    auto max_gap = [&a](const Trajectory& b) {
      double gap = 0;
      for (std::size_t r = 0; r < a.rows(); ++r) {
        CHECK(b(r, 0) == Approx(a(r, 0)).margin(1e-12));
        for (int i = 0; i < 2; ++i)
          gap = std::max(gap, std::abs(b(r, a.layout().q(i)) - a(r, a.layout().q(i))));
      }
      return gap;
    };
    const double gap_1k = max_gap(sampled_1k.integration.trajectory);
    const double gap_2k = max_gap(sampled_2k.integration.trajectory);
    const double scale = std::max(a.layout().n(), 1) * continuous.metrics.coordinates[0].peak_deviation;
    std::cout << "case2 " << controller_name(c) << ": max |q_1kHz - q| " << gap_1k
              << ", max |q_2kHz - q| " << gap_2k << "\n";
    CHECK(gap_1k < 1e-2 * scale);
    // A zero-order hold is a first-order method: halving the period halves the gap.
    CHECK(gap_2k / gap_1k == Approx(0.5).margin(0.15));
  }
}

TEST_CASE("output grid: uniform, ends exactly at t_end") {
  const std::vector<double> g = output_grid(1.0, 0.3);
  REQUIRE(g.size() == 5);
  CHECK(g[3] == Approx(0.9));
  CHECK(g.back() == 1.0);
  const std::vector<double> h = output_grid(100, 0.01);
  CHECK(h.size() == 10001);
  CHECK(h.back() == 100);
}

TEST_CASE("the output grid of a long horizon is computed on demand") {
  // t_end = 1e12 at dt = 0.01 has 1e14 instants: an array of them was the
  // std::bad_alloc of issue 14.
  const OutputGrid g(1e12, 0.01);
  CHECK(g.size() == 100000000000001u);
  CHECK(g[12345] == 12345 * 0.01);
  CHECK(g.back() == 1e12);
  auto last = g.end();
  CHECK(*--last == 1e12);
}

namespace {

// Counts rows and keeps none, like the CSV writer.
struct CountingSink : RowSink {
  std::size_t rows = 0;
  double last_t = -1;
  void add(const double* row) override {
    ++rows;
    last_t = row[0];
  }
};

}  // namespace

TEST_CASE("a run streamed to a sink gives the same rows and metrics as one kept in memory") {
  RunSetup setup = scenario_setup(sys(), 0);
  setup.t_end = 40;  // q2 settles at 22 s (case 1)
  for (double rate : {0.0, 500.0}) {
    IntegrationOptions options;
    options.rate_hz = rate;
    const RunResult kept = simulate(sys(), setup, Controller::Adaptive, options);
    Trajectory copy{RowLayout(sys())};
    const RunResult streamed = simulate(sys(), setup, Controller::Adaptive, options, copy);
    CHECK(streamed.integration.trajectory.empty());
    CHECK(streamed.integration.rows == kept.integration.rows);
    REQUIRE(copy.rows() == kept.integration.trajectory.rows());
    bool same = true;
    for (std::size_t r = 0; r < copy.rows(); ++r)
      for (int c = 0; c < copy.layout().width(); ++c)
        same = same && copy(r, c) == kept.integration.trajectory(r, c);
    CHECK(same);
    if (rate == 0) REQUIRE_FALSE(std::isnan(kept.metrics.coordinates[1].settling.time));
    for (int i = 0; i < 2; ++i) {
      const double a = streamed.metrics.coordinates[i].settling.time;
      const double b = kept.metrics.coordinates[i].settling.time;
      CHECK(((std::isnan(a) && std::isnan(b)) || a == b));
    }
    CHECK(streamed.metrics.inputs[0].integral_square == kept.metrics.inputs[0].integral_square);

    // Progress is told the simulated time as the run goes.
    CountingSink counting;
    double last_progress = -1;
    std::size_t calls = 0;
    simulate(sys(), setup, Controller::Standard, options, counting, [&](double t) {
      CHECK(t >= last_progress);
      last_progress = t;
      ++calls;
    });
    CHECK(counting.rows == 4001);
    CHECK(counting.last_t == 40);
    CHECK(last_progress == 40);
    CHECK(calls >= counting.rows);
  }
}

TEST_CASE("bad integration options are refused before anything runs") {
  IntegrationOptions o;
  o.rtol = 0;
  CHECK_THROWS_WITH(validate_integration_options(o), Catch::Contains("tolerances must be positive"));
  o = IntegrationOptions{};
  o.atol = std::numeric_limits<double>::infinity();  // accepted before: the run then diverged
  CHECK_THROWS_WITH(validate_integration_options(o), Catch::Contains("positive and finite"));
  o = IntegrationOptions{};
  o.rate_hz = -1;
  CHECK_THROWS_WITH(validate_integration_options(o), Catch::Contains("sample rate"));
}
