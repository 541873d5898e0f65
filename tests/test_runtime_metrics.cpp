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
