// How firmware sees the plant: positions read through encoders (quantized),
// with additive noise (seeded, reproducible on every platform), and
// velocities and accelerations estimated from those readings by filtered
// finite differences, one sample at a time.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace idapbc::runtime {

/// Mid-tread quantizer of step `resolution`: the reading nearest to x,
/// resolution * round(x / resolution). A resolution of 0 reads x exactly.
double quantize(double x, double resolution);

/// Zero-mean Gaussian noise from a seed: mt19937_64 (its output is fixed by
/// the C++ standard) through the Box-Muller transform (written here, since
/// std::normal_distribution differs between standard libraries), so a seed
/// gives the same sequence everywhere.
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed);
  /// The next sample of N(0, sigma^2).
  double next(double sigma);

 private:
  double uniform();  // in (0, 1)
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

/// The first-order low-pass y_k = y_{k-1} + alpha (x_k - y_{k-1}) with
/// alpha = 1 - exp(-2 pi f_c T): the continuous filter 1/(1 + s/(2 pi f_c))
/// sampled exactly at period T under a held input (its step response is
/// 1 - exp(-2 pi f_c t) at every sample). f_c = 0 means no filter (alpha = 1).
double low_pass_alpha(double cutoff_hz, double period);

/// Velocity and acceleration of n coordinates from their sampled positions,
/// the way firmware estimates them: the backward difference of the positions,
/// low-pass filtered, is the velocity; the backward difference of that
/// velocity, low-pass filtered with the same alpha, is the acceleration.
/// (The velocity lags the true one by about T/2 + 1/(2 pi f_c), the
/// acceleration by about T + 2/(2 pi f_c).)
class DerivativeEstimator {
 public:
  /// `q_dot0`: the velocity the firmware starts from (the acceleration starts at 0).
  DerivativeEstimator(double period, double alpha, std::vector<double> q_dot0);

  /// Takes the reading of the next sample (n values). The first reading only
  /// starts the differences: the estimates stay at their initial values.
  void update(const double* q_measured);

  const std::vector<double>& q_dot() const { return q_dot_; }
  const std::vector<double>& q_ddot() const { return q_ddot_; }

 private:
  double period_, alpha_;
  std::vector<double> q_prev_, q_dot_, q_ddot_;
  bool started_ = false;
};

}  // namespace idapbc::runtime
