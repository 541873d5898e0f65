// The firmware loop of runtime/firmware.hpp and its parts on closed-form
// signals: the encoder quantizer, the seeded noise, the first-order filter
// and the derivative estimator (q_ddot converges to the true one), the
// actuator (delay, saturation, rate limit), the rules of every setting, and
// whole runs on the hand-written ball and beam: limits respected, settings
// off = the exact loop of today, bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "actuation.hpp"
#include "fixtures/hand_ball_and_beam.hpp"
#include "hardware_options.hpp"
#include "hardware_rules.hpp"
#include "measurement.hpp"
#include "overrides.hpp"
#include "simulate.hpp"
#include "user_error.hpp"

namespace {

using namespace idapbc::runtime;

const idapbc_system& sys() { return *hand_ball_and_beam(); }
constexpr double kPi = 3.14159265358979323846;

RunSetup short_case(int index, double t_end = 2) {
  RunSetup s = scenario_setup(sys(), index);
  s.t_end = t_end;
  return s;
}

}  // namespace

TEST_CASE("the encoder reads the nearest multiple of its resolution") {
  const double step = 2 * kPi / 4096;
  double worst = 0;
  for (int i = -5000; i <= 5000; ++i) {
    const double x = 0.000731 * i;
    const double read = quantize(x, step);
    worst = std::max(worst, std::abs(read - x));
    CHECK(std::abs(read / step - std::nearbyint(read / step)) < 1e-9);  // a whole count
  }
  CHECK(worst <= step / 2 * (1 + 1e-12));
  CHECK(worst > 0.45 * step);  // and the error really reaches half a count
  CHECK(quantize(0.3 * step, step) == 0);
  CHECK(quantize(0.7 * step, step) == step);
  CHECK(quantize(-1.2 * step, step) == -step);
  CHECK(quantize(0.123456789, 0) == 0.123456789);  // no encoder: exact
}

TEST_CASE("the first-order filter samples 1/(1 + s/(2 pi f_c)) exactly: step response") {
  const double T = 1e-3, fc = 20;
  const double alpha = low_pass_alpha(fc, T);
  CHECK(alpha == Approx(1 - std::exp(-2 * kPi * fc * T)).epsilon(1e-14));
  CHECK(low_pass_alpha(0, T) == 1);  // no cut-off: no filter
  // A ramp q = c t has the raw differences c from the first step on: the
  // velocity estimate is the filter's step response c (1 - exp(-2 pi f_c t)).
  const double c = 0.7;
  DerivativeEstimator estimator(T, alpha, {0.0});
  for (int k = 0; k <= 200; ++k) {
    const double q = c * k * T;
    estimator.update(&q);
    CHECK(estimator.q_dot()[0] == Approx(c * (1 - std::exp(-2 * kPi * fc * k * T))).margin(1e-12));
  }
}

TEST_CASE("the estimated q_ddot converges to the true one") {
  SECTION("a parabola: exactly, once the filters have settled") {
    const double T = 1e-3, a = -3.2;
    DerivativeEstimator estimator(T, low_pass_alpha(50, T), {0.0});
    for (int k = 0; k <= 2000; ++k) {
      const double q = 0.5 * a * (k * T) * (k * T);
      estimator.update(&q);
    }
    CHECK(estimator.q_ddot()[0] == Approx(a).epsilon(1e-9));
  }
  SECTION("a sine: the error falls as the rate and the cut-off rise together") {
    const double omega = 2 * kPi * 0.5;  // 0.5 Hz, like the beam's motion
    std::vector<double> errors;
    for (double rate : {1e3, 1e4, 1e5}) {
      const double T = 1 / rate;
      DerivativeEstimator estimator(T, low_pass_alpha(rate / 20, T), {omega});
      double worst = 0;
      const int samples = static_cast<int>(4 / T);
      for (int k = 0; k <= samples; ++k) {
        const double t = k * T;
        const double q = std::sin(omega * t);
        estimator.update(&q);
        if (t > 2) worst = std::max(worst, std::abs(estimator.q_ddot()[0] + omega * omega * q));
      }
      errors.push_back(worst);
    }
    // The lag T + 2/(2 pi f_c) falls 10x per step: so does the error (O(lag)).
    CHECK(errors[0] < 0.2 * omega * omega);
    CHECK(errors[1] < 0.15 * errors[0]);
    CHECK(errors[2] < 0.15 * errors[1]);
  }
}

TEST_CASE("seeded noise: one seed one sequence, N(0, sigma^2)") {
  GaussianNoise a(7), b(7), c(8);
  bool differs = false;
  double sum = 0, square = 0;
  const int samples = 200000;
  for (int i = 0; i < samples; ++i) {
    const double x = a.next(0.5);
    CHECK(x == b.next(0.5));
    differs = differs || x != c.next(0.5);
    sum += x;
    square += x * x;
  }
  CHECK(differs);
  CHECK(std::abs(sum / samples) < 0.01);
  CHECK(std::sqrt(square / samples) == Approx(0.5).epsilon(0.01));
}

TEST_CASE("the actuator: delay, then saturation, then rate limit") {
  SECTION("a one-sample delay applies each command one sample later, 0 first") {
    Actuator act(1, 1e-3, 1, {}, {});
    CHECK(act.step({5})[0] == 0);
    CHECK(act.step({7})[0] == 5);
    CHECK(act.step({-2})[0] == 7);
  }
  SECTION("saturation clips, the rate limit slews, both hold at every sample") {
    Actuator act(1, 1e-3, 0, {20}, {1000});  // at most 1 N m per sample
    std::vector<double> applied;
    for (double command : {100.0, 100.0, -100.0, 3.0, 3.2, 3.2}) applied.push_back(act.step({command})[0]);
    CHECK(applied == std::vector<double>{1, 2, 1, 2, 3, 3.2});
    Actuator fast(1, 1e-3, 0, {20}, {1e9});
    CHECK(fast.step({100})[0] == 20);
    CHECK(fast.step({-100})[0] == -20);
  }
}

TEST_CASE("every setting is held to its rule, with a message naming it") {
  HardwareOptions h;
  const auto message = [&](const std::string& name, const std::vector<double>& values) {
    try {
      set_hardware(sys(), name, values, h);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(message("u_max", {-1}) == "u_max must be > 0, got -1");
  CHECK(message("u_max", {0}) == "u_max must be > 0, got 0");
  CHECK(message("du_max", {1, 2}) == "du_max expects 1 value, got 2");
  CHECK(message("encoder_counts", {0, 4096}) ==
        "encoder_counts must be a whole number of counts from 1 to 2^40, got 0");
  CHECK(message("encoder_counts", {4096.5, 4096}) ==
        "encoder_counts must be a whole number of counts from 1 to 2^40, got 4096.5");
  CHECK(message("encoder_range", {40}) == "encoder_range expects 2 comma-separated values, got 1");
  CHECK(message("noise", {0.001, -0.1}) == "noise must be >= 0, got -0.1");
  CHECK(message("delay_samples", {0.5}) ==
        "delay_samples must be a whole number of samples from 0 to 1000, got 0.5");
  CHECK(message("filter_cutoff", {0}) == "filter_cutoff must be > 0, got 0");
  CHECK(message("noise_seed", {-1}) == "noise_seed must be a whole number from 0 to 2^53, got -1");
  CHECK(message("u_max", {20}).empty());
  CHECK_FALSE(set_hardware(sys(), "kv", {1}, h));  // not a hardware setting

  const auto invalid = [&](const HardwareOptions& o, double rate) {
    try {
      validate_hardware(sys(), o, rate);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  HardwareOptions cutoff;
  cutoff.filter_cutoff_hz = 500;
  CHECK(invalid(cutoff, 1000) ==
        "filter_cutoff = 500 Hz must be below the Nyquist frequency 500 Hz of the sample rate 1000 Hz");
  CHECK(invalid(cutoff, 1001).empty());
  CHECK_THAT(invalid(cutoff, 0), Catch::Contains("need a sample rate"));
  HardwareOptions counts;
  counts.encoder_counts = std::vector<double>{4096, 4096};
  CHECK(invalid(counts, 1000) == "encoder_counts needs encoder_range, the span the counts cover");
  HardwareOptions rate_only;
  rate_only.rate_hz = 1000;
  CHECK_FALSE(rate_only.firmware());
  CHECK(invalid(rate_only, 1000).empty());
}

TEST_CASE("--set takes the hardware settings, checked by the same rule") {
  RunSetup s = short_case(0);
  apply_overrides(sys(), {"u_max=20", "encoder_counts=4096,4096", "filter_cutoff=50"}, s);
  REQUIRE(s.hardware.u_max);
  CHECK(*s.hardware.u_max == std::vector<double>{20});
  CHECK(s.hardware.firmware());
  CHECK_THROWS_WITH(apply_overrides(sys(), {"u_max=-3"}, s), "--set 'u_max=-3': u_max must be > 0, got -3");
  CHECK_THROWS_WITH(apply_overrides(sys(), {"u_max=20", "u_max=30"}, s),
                    Catch::Contains("u_max is already set by --set 'u_max=20'"));
}

TEST_CASE("settings off, or the rate alone: the exact loop of today, bit for bit") {
  const RunSetup plain = short_case(1);
  IntegrationOptions at_1k;
  at_1k.rate_hz = 1000;
  const RunResult today = simulate(sys(), plain, Controller::Adaptive, at_1k);
  RunSetup with_rate = plain;
  with_rate.hardware.rate_hz = 1000;  // a scenario's `rate`
  const RunResult keyed = simulate(sys(), with_rate, Controller::Adaptive, IntegrationOptions{});
  REQUIRE(today.integration.trajectory.rows() == keyed.integration.trajectory.rows());
  CHECK(keyed.integration.trajectory.layout().width() == today.integration.trajectory.layout().width());
  for (std::size_t r = 0; r < today.integration.trajectory.rows(); ++r)
    for (int c = 0; c < today.integration.trajectory.layout().width(); ++c)
      REQUIRE(today.integration.trajectory(r, c) == keyed.integration.trajectory(r, c));
  // The exact-loop setup of a firmware run is that run.
  RunSetup firmware = with_rate;
  firmware.hardware.u_max = std::vector<double>{20};
  CHECK_FALSE(exact_loop_setup(firmware).hardware.firmware());
  CHECK(exact_loop_setup(firmware).hardware.rate_hz == 1000.0);
}

TEST_CASE("a firmware run keeps |u| <= u_max and |du/dt| <= du_max, and says what it saw") {
  RunSetup s = short_case(0, 3);
  s.hardware.rate_hz = 1000;
  s.hardware.encoder_counts = std::vector<double>{4096, 4096};
  s.hardware.encoder_range = std::vector<double>{40, 2 * kPi};
  s.hardware.filter_cutoff_hz = 30;
  s.hardware.delay_samples = 1;
  s.hardware.u_max = std::vector<double>{20};
  s.hardware.du_max = std::vector<double>{500};
  const RunResult run = simulate(sys(), s, Controller::Adaptive, IntegrationOptions{});
  const Trajectory& tr = run.integration.trajectory;
  REQUIRE(tr.rows() > 100);
  const RowLayout& L = tr.layout();
  REQUIRE(L.firmware());
  CHECK(L.column_names(sys())[L.u_cmd(0)] == "u_cmd");
  double peak = 0, command_peak = 0;
  for (std::size_t r = 0; r < tr.rows(); ++r) {
    peak = std::max(peak, std::abs(tr(r, L.u(0))));
    command_peak = std::max(command_peak, std::abs(tr(r, L.u_cmd(0))));
    if (r > 0) CHECK(std::abs(tr(r, L.u(0)) - tr(r - 1, L.u(0))) <= 500 * 0.01 + 1e-9);
    // Readings are whole counts of the q2 encoder.
    const double counts = tr(r, L.q_meas(1)) / (2 * kPi / 4096);
    CHECK(std::abs(counts - std::nearbyint(counts)) < 1e-6);
  }
  CHECK(peak <= 20);
  CHECK(peak > 19);              // the limit is reached: the command asks for more
  CHECK(command_peak > 20);
  CHECK(run.firmware);
}

TEST_CASE("exact positions at a high rate: the firmware loop approaches the exact loop") {
  // No encoder, no noise: only the estimated q_dot and q_ddot differ, and
  // their lag (about T + 2/(2 pi f_c)) falls with the sample period.
  RunSetup s = short_case(1, 2);
  std::vector<double> gaps;
  for (double rate : {1e4, 1e5}) {
    s.hardware.rate_hz = rate;
    s.hardware.filter_cutoff_hz = rate / 10;
    const RunResult firmware = simulate(sys(), s, Controller::Adaptive, IntegrationOptions{});
    const RunResult exact = simulate(sys(), exact_loop_setup(s), Controller::Adaptive, IntegrationOptions{});
    REQUIRE_FALSE(firmware.integration.failed);
    const Trajectory &a = firmware.integration.trajectory, &b = exact.integration.trajectory;
    double gap = 0;
    for (std::size_t r = 0; r < b.rows(); ++r) gap = std::max(gap, std::abs(a(r, 2) - b(r, 2)));
    gaps.push_back(gap);
  }
  CHECK(gaps[0] < 0.01);  // q2 within 0.6 deg over the swing from 91.7 deg
  CHECK(gaps[1] < 0.2 * gaps[0]);
}
