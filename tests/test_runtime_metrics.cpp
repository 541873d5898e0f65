// The metrics of docs/metrics.md on signals whose answers are known in
// closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "metrics.hpp"

namespace {

using namespace idapbc::runtime;

std::vector<double> grid(double t_end, double dt) {
  std::vector<double> t;
  for (int i = 0; i * dt <= t_end + 1e-12; ++i) t.push_back(i * dt);
  return t;
}

template <class F>
std::vector<double> sample(const std::vector<double>& t, F f) {
  std::vector<double> x;
  for (double ti : t) x.push_back(f(ti));
  return x;
}

}  // namespace

TEST_CASE("2% settling of exp(-t/tau) from the initial deviation is tau ln 50") {
  const auto t = grid(20, 0.001);
  const double tau = 2;
  const Settling s = settling_time(t, sample(t, [&](double x) { return 3 + 5 * std::exp(-x / tau); }), 3);
  CHECK(s.basis == BandBasis::Initial);
  CHECK(s.band == Approx(0.1));
  CHECK(s.time == Approx(tau * std::log(50.0)).epsilon(1e-6));
}

TEST_CASE("a decaying oscillation settles when its envelope last leaves the band") {
  // x = e^{-t} cos(2 pi t): |x| <= e^{-t} with equality at every half-integer
  // t, so the last excursion beyond 0.02 is the last half-integer before
  // ln 50 = 3.91: t = 3.5 (|x| = e^-3.5 = 0.030), and the final crossing lies
  // before the next zero of the cosine, 3.75.
  const auto t = grid(10, 0.0005);
  const Settling s = settling_time(t, sample(t, [](double x) { return std::exp(-x) * std::cos(2 * M_PI * x); }), 0);
  CHECK(s.time > 3.5);
  CHECK(s.time < 3.75);
  // At the crossing, |x| equals the band.
  CHECK(std::exp(-s.time) * std::abs(std::cos(2 * M_PI * s.time)) == Approx(0.02).epsilon(1e-3));
  // Overshoot: the first negative peak near t = 0.5, about e^-0.5 (a bit earlier
  // because of the decay).
  CHECK(overshoot(sample(t, [](double x) { return std::exp(-x) * std::cos(2 * M_PI * x); }), 0) ==
        Approx(std::exp(-0.5)).epsilon(0.03));
}

TEST_CASE("a coordinate starting at its target is measured against its peak deviation") {
  // x = t e^{-t}: peak 1/e at t = 1; band 0.02/e.
  const auto t = grid(30, 0.001);
  const auto x = sample(t, [](double s) { return s * std::exp(-s); });
  const Settling s = settling_time(t, x, 0);
  CHECK(s.basis == BandBasis::Peak);
  CHECK(s.band == Approx(0.02 / std::exp(1.0)).epsilon(1e-6));
  const double expected = s.time;
  CHECK(expected * std::exp(-expected) == Approx(s.band).epsilon(1e-4));
  CHECK(expected > 1);
  CHECK(std::isnan(overshoot(x, 0)));  // starts on target: undefined
}

TEST_CASE("a signal still outside the band at the end is not settled; one never outside settles at t0") {
  const auto t = grid(5, 0.01);
  CHECK(std::isnan(settling_time(t, sample(t, [](double s) { return std::cos(s); }), 0).time));
  CHECK(settling_time(t, std::vector<double>(t.size(), 1.0), 1.0).time == 0);
}

TEST_CASE("integral of u^2 and peak |u|") {
  const auto t = grid(M_PI, M_PI / 10000);
  const auto u = sample(t, [](double s) { return 2 * std::sin(s); });
  CHECK(integral_of_square(t, u) == Approx(2 * M_PI).epsilon(1e-6));  // int 4 sin^2 = 2 pi
  CHECK(peak_deviation(u, 0) == Approx(2).epsilon(1e-6));
}

namespace {

// The whole-record definition of docs/metrics.md, kept here as the
// reference the sample-by-sample SettlingTracker must reproduce exactly.
Settling reference_settling(const std::vector<double>& t, const std::vector<double>& x,
                            double target, double fraction = 0.02) {
  const double initial = std::abs(x.front() - target);
  const double peak = peak_deviation(x, target);
  Settling s;
  s.basis = initial >= 0.1 * peak ? BandBasis::Initial : BandBasis::Peak;
  s.band = fraction * (s.basis == BandBasis::Initial ? initial : peak);
  std::size_t last_outside = x.size();
  for (std::size_t i = x.size(); i-- > 0;)
    if (std::abs(x[i] - target) > s.band) {
      last_outside = i;
      break;
    }
  if (last_outside == x.size()) {
    s.time = t.front();
  } else if (last_outside + 1 == x.size()) {
    s.time = std::nan("");
  } else {
    const double e0 = x[last_outside] - target, e1 = x[last_outside + 1] - target;
    const double edge = std::copysign(s.band, e0);
    s.time = t[last_outside] + (e0 - edge) / (e0 - e1) * (t[last_outside + 1] - t[last_outside]);
  }
  return s;
}

}  // namespace

TEST_CASE("settling sample by sample equals the whole-record definition, bit for bit") {
  const auto t = grid(40, 0.01);
  const std::vector<std::vector<double>> signals = {
      sample(t, [](double s) { return 1 + 2 * std::exp(-s / 3); }),                 // initial basis
      sample(t, [](double s) { return s * std::exp(-s) * std::cos(3 * s); }),       // peak basis
      // Peaks that grow three times before the decay: the band moves late.
      sample(t, [](double s) { return 0.01 + std::sin(s) * s * std::exp(-s / 5); }),
      sample(t, [](double s) { return std::cos(s); }),                              // never settles
      std::vector<double>(t.size(), 0.5),                                           // on target
  };
  for (std::size_t k = 0; k < signals.size(); ++k) {
    INFO("signal " << k);
    for (double target : {0.0, 0.5, 1.0}) {
      const Settling a = settling_time(t, signals[k], target), b = reference_settling(t, signals[k], target);
      CHECK(a.basis == b.basis);
      CHECK(a.band == b.band);
      if (std::isnan(b.time))
        CHECK(std::isnan(a.time));
      else
        CHECK(a.time == b.time);
    }
  }
}

TEST_CASE("MetricsRecorder folds rows in with constant memory and the batch answers") {
  // Two coordinates, one input, one estimate: a 2-1-1 layout.
  const RowLayout layout(2, 1, 1);
  const auto t = grid(10, 0.01);
  Trajectory rows(layout);
  for (double s : t) {
    std::vector<double> row(layout.width(), 0.0);
    row[layout.t()] = s;
    row[layout.q(0)] = 2 * std::exp(-s);
    row[layout.q(1)] = s * std::exp(-s);
    row[layout.u(0)] = std::sin(s);
    row[layout.beta_hat(0)] = s;
    row[layout.dHd_star_dt_measured()] = std::sin(s) - 0.5;
    row[layout.dHd_star_dt_predicted()] = std::sin(s) - 0.5 + 1e-3 * s;
    rows.add(row.data());
  }
  const RunMetrics m = compute_metrics(rows, {0, 0}, 1.5);
  CHECK(m.t_final == 10);
  CHECK(m.wall_seconds == 1.5);
  CHECK(m.coordinates[0].settling.time ==
        reference_settling(rows.column(layout.t()), rows.column(layout.q(0)), 0).time);
  CHECK(m.coordinates[1].settling.basis == BandBasis::Peak);
  CHECK(m.coordinates[1].peak_deviation == peak_deviation(rows.column(layout.q(1)), 0));
  CHECK(std::isnan(m.coordinates[1].overshoot));
  CHECK(m.inputs[0].integral_square ==
        integral_of_square(rows.column(layout.t()), rows.column(layout.u(0))));
  CHECK(m.final_beta_hat[0] == 10);
  CHECK(m.max_dHd_star_dt == Approx(0.5));
  CHECK(m.t_max_dHd_star_dt == Approx(M_PI / 2).margin(0.01));
  CHECK(m.max_prediction_error == Approx(1e-2));
  CHECK(std::isnan(MetricsRecorder(layout, {0, 0}).result(0).t_final));  // no rows
}
