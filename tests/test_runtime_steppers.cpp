// The stiff integrators (runtime/steppers.*, docs/codegen.md "Integrators")
// against dopri5 computed in the same run: every scenario of every shipped
// system (the ball and beam's paper cases 1-3 among them), both adaptive laws
// and the standard controller, with the scenario's beta_true and with
// beta_true = 0, end within 1e-6 of dopri5 at rtol 1e-9 (CVODE at 1e-11, see
// rtol_of), and so do the faster settings the docs recommend (rosenbrock4 at
// rtol 1e-8, atol 3e-9; dopri5 at atol 1e-10); the sampled-data and firmware
// modes too, and a table without derivatives (finite differences).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "builtin_systems.hpp"
#include "fixtures/hand_ball_and_beam.hpp"
#include "integrate.hpp"
#include "run_setup.hpp"
#include "user_error.hpp"

namespace {

using namespace idapbc::runtime;

constexpr Integrator kStiff[] = {Integrator::Rosenbrock4, Integrator::Cvode};

// The tolerance each method needs to end within 1e-6 of dopri5 at rtol 1e-9
// everywhere. CVODE's BDF controls its local error in a weighted RMS norm
// and its global error is larger at the same rtol: at 1e-9 it ends 3.5e-5
// away on the ball and beam's case 2 (standard, an excursion to q1 = -3.8 m,
// where dopri5 at 1e-9 and 1e-11 differ by 1e-6 themselves), at 1e-11 within 1e-7.
double rtol_of(Integrator method) { return method == Integrator::Cvode ? 1e-11 : 1e-9; }

/// The state (q, q_dot, beta_hat) of a run's last row.
std::vector<double> final_state(const Integration& run) {
  const Trajectory& t = run.trajectory;
  const RowLayout& l = t.layout();
  std::vector<double> x;
  const std::size_t last = t.rows() - 1;
  for (int i = 0; i < l.n(); ++i) x.push_back(t(last, l.q(i)));
  for (int i = 0; i < l.n(); ++i) x.push_back(t(last, l.q_dot(i)));
  for (int i = 0; i < l.k(); ++i) x.push_back(t(last, l.beta_hat(i)));
  return x;
}

IntegrationOptions options_of(Integrator method, double rate_hz = 0) {
  IntegrationOptions options;
  options.method = method;
  options.rtol = rtol_of(method);
  options.rate_hz = rate_hz;
  return options;
}

Integration run(const idapbc_system& sys, const RunSetup& setup, Controller c,
                const IntegrationOptions& options) {
  ClosedLoop loop(sys, setup, c);
  return integrate(loop, options);
}

Integration run(const idapbc_system& sys, const RunSetup& setup, Controller c, Integrator method,
                double rate_hz = 0) {
  return run(sys, setup, c, options_of(method, rate_hz));
}

/// The faster settings docs/codegen.md ("Integrators") and docs/sweeps.md
/// recommend: looser tolerances that still end where the default ends.
std::vector<IntegrationOptions> fast_settings() {
  IntegrationOptions rosenbrock, dopri5;
  rosenbrock.method = Integrator::Rosenbrock4;
  rosenbrock.rtol = 1e-8;
  rosenbrock.atol = 3e-9;
  dopri5.atol = 1e-10;
  return {rosenbrock, dopri5};
}

/// Every setting ends where dopri5 at rtol 1e-9 ends (1e-6, relative above
/// 1), or fails where dopri5 fails. Returns whether dopri5 reached t_end.
bool require_same_end(const idapbc_system& sys, const RunSetup& setup, Controller c,
                      const std::vector<IntegrationOptions>& settings, double rate_hz = 0) {
  const Integration reference = run(sys, setup, c, Integrator::Dopri5, rate_hz);
  for (IntegrationOptions options : settings) {
    options.rate_hz = rate_hz;
    const Integrator method = options.method;
    INFO(integrator_name(method) << " at rtol " << options.rtol << ", atol " << options.atol);
    const Integration stiff = run(sys, setup, c, options);
    INFO("dopri5: " << reference.failure << "; stiff: " << stiff.failure);
    REQUIRE(stiff.failed == reference.failed);
    if (reference.failed) continue;
    REQUIRE(stiff.rows == reference.rows);
    if (method != Integrator::Dopri5) CHECK(stiff.jacobian_evaluations > 0);
    const std::vector<double> want = final_state(reference), got = final_state(stiff);
    for (std::size_t i = 0; i < want.size(); ++i) {
      INFO("state " << i << ": dopri5 " << want[i] << ", " << integrator_name(method) << " "
                    << got[i]);
      CHECK(std::abs(got[i] - want[i]) <= 1e-6 * std::max(1.0, std::abs(want[i])));
    }
  }
  return !reference.failed;
}

/// The stiff methods at rtol_of.
bool require_same_end(const idapbc_system& sys, const RunSetup& setup, Controller c,
                      double rate_hz = 0) {
  std::vector<IntegrationOptions> settings;
  for (Integrator method : kStiff) settings.push_back(options_of(method));
  return require_same_end(sys, setup, c, settings, rate_hz);
}

}  // namespace

TEST_CASE("stiff integrators end where dopri5 ends on every shipped scenario", "[steppers]") {
  int compared = 0, runs = 0;
  for (idapbc_system_fn entry : idapbc::builtin_systems()) {
    const idapbc_system& sys = *entry();
    for (int s = 0; s < sys.n_scenarios; ++s) {
      for (bool zero_beta : {false, true}) {
        RunSetup setup = scenario_setup(sys, s);
        if (zero_beta) std::fill(setup.beta_true.begin(), setup.beta_true.end(), 0.0);
        INFO(sys.name << " " << setup.scenario << (zero_beta ? ", beta_true = 0" : ""));
        for (int law : {IDAPBC_LAW_PAPER, IDAPBC_LAW_MATCHED}) {
          setup.law = law;
          INFO("adaptive, law " << law_name(law));
          compared += require_same_end(sys, setup, Controller::Adaptive);
          ++runs;
        }
        INFO("standard");
        compared += require_same_end(sys, setup, Controller::Standard);
        ++runs;
      }
    }
  }
  // Runs where the loop turns singular are compared by failing alike; most end.
  CHECK(compared >= runs * 3 / 4);
}

TEST_CASE("the fast settings end where dopri5 at rtol 1e-9 ends on every shipped scenario",
          "[steppers]") {
  int compared = 0, runs = 0;
  for (idapbc_system_fn entry : idapbc::builtin_systems()) {
    const idapbc_system& sys = *entry();
    for (int s = 0; s < sys.n_scenarios; ++s) {
      for (bool zero_beta : {false, true}) {
        RunSetup setup = scenario_setup(sys, s);
        if (zero_beta) std::fill(setup.beta_true.begin(), setup.beta_true.end(), 0.0);
        INFO(sys.name << " " << setup.scenario << (zero_beta ? ", beta_true = 0" : ""));
        for (int law : {IDAPBC_LAW_PAPER, IDAPBC_LAW_MATCHED}) {
          setup.law = law;
          INFO("adaptive, law " << law_name(law));
          compared += require_same_end(sys, setup, Controller::Adaptive, fast_settings());
          ++runs;
        }
        INFO("standard");
        compared += require_same_end(sys, setup, Controller::Standard, fast_settings());
        ++runs;
      }
    }
  }
  CHECK(compared >= runs * 3 / 4);
}

TEST_CASE("stiff integrators keep the sampled-data and firmware modes", "[steppers]") {
  const idapbc_system& sys = *idapbc::builtin_systems().front()();  // ball_and_beam
  REQUIRE(std::string(sys.name) == "ball_and_beam");
  RunSetup setup = scenario_setup(sys, find_scenario(sys, "case1"));
  setup.t_end = 5;
  for (Controller c : {Controller::Adaptive, Controller::Standard}) {
    INFO(controller_name(c) << " at 1 kHz");
    CHECK(require_same_end(sys, setup, c, 1000));
  }
  setup.hardware.encoder_counts = std::vector<double>{4096, 4096};
  setup.hardware.encoder_range = std::vector<double>{100, 6.3};
  REQUIRE(setup.hardware.firmware());
  INFO("firmware loop at 1 kHz, standard controller");
  CHECK(require_same_end(sys, setup, Controller::Standard, 1000));
}

TEST_CASE("a table without derivatives integrates with finite-difference Jacobians",
          "[steppers]") {
  const idapbc_system& sys = *hand_ball_and_beam();
  RunSetup setup = scenario_setup(sys, 0);
  setup.t_end = 10;
  for (Integrator method : kStiff) {
    INFO(integrator_name(method));
    const Integration stiff = run(sys, setup, Controller::Adaptive, method);
    REQUIRE_FALSE(stiff.failed);
    CHECK_FALSE(stiff.analytic_jacobian);
    CHECK(stiff.jacobian_evaluations > 0);
  }
  CHECK(require_same_end(sys, setup, Controller::Adaptive));
}

TEST_CASE("integrator names", "[steppers]") {
  for (Integrator m : {Integrator::Dopri5, Integrator::Rosenbrock4, Integrator::Cvode})
    CHECK(parse_integrator(integrator_name(m)) == m);
  CHECK(integrator_names() == "dopri5|rosenbrock4|cvode");
  CHECK_THROWS_AS(parse_integrator("euler"), UserError);
}
