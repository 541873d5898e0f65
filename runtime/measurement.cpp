#include "measurement.hpp"

#include <cmath>
#include <utility>

namespace idapbc::runtime {

double quantize(double x, double resolution) {
  if (!(resolution > 0)) return x;
  return resolution * std::nearbyint(x / resolution);
}

GaussianNoise::GaussianNoise(std::uint64_t seed) : engine_(seed) {}

double GaussianNoise::uniform() {
  // 53 random bits, shifted by half a step so that 0 never comes out.
  return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
}

double GaussianNoise::next(double sigma) {
  if (has_spare_) {
    has_spare_ = false;
    return sigma * spare_;
  }
  const double radius = std::sqrt(-2 * std::log(uniform()));
  const double angle = 2 * 3.14159265358979323846 * uniform();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return sigma * radius * std::cos(angle);
}

double low_pass_alpha(double cutoff_hz, double period) {
  if (!(cutoff_hz > 0)) return 1;
  return -std::expm1(-2 * 3.14159265358979323846 * cutoff_hz * period);
}

DerivativeEstimator::DerivativeEstimator(double period, double alpha, std::vector<double> q_dot0)
    : period_(period),
      alpha_(alpha),
      q_prev_(q_dot0.size(), 0.0),
      q_dot_(std::move(q_dot0)),
      q_ddot_(q_dot_.size(), 0.0) {}

void DerivativeEstimator::update(const double* q) {
  const std::size_t n = q_prev_.size();
  if (started_) {
    for (std::size_t i = 0; i < n; ++i) {
      const double v_raw = (q[i] - q_prev_[i]) / period_;
      const double v = q_dot_[i] + alpha_ * (v_raw - q_dot_[i]);
      const double a_raw = (v - q_dot_[i]) / period_;
      q_ddot_[i] += alpha_ * (a_raw - q_ddot_[i]);
      q_dot_[i] = v;
    }
  }
  started_ = true;
  for (std::size_t i = 0; i < n; ++i) q_prev_[i] = q[i];
}

}  // namespace idapbc::runtime
