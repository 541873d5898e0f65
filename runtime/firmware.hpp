// The controller as firmware runs it at each sample instant: it reads the
// positions through the encoders (quantized, noisy), estimates q_dot and
// q_ddot by filtered differences of those readings, forms p = M(q) q_dot from
// them, evaluates u* = u0 + U1 q_ddot and beta_hat_dot = b0 + B1 q_ddot with
// the *estimated* q_ddot (no algebraic loop is solved: hardware cannot), and
// hands u* to the actuator (delay, saturation, rate limit). beta_hat is
// integrated explicitly, one held rate per sample.
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <optional>
#include <vector>

#include "actuation.hpp"
#include "closed_loop.hpp"
#include "measurement.hpp"

namespace idapbc::runtime {

/// What the firmware read and computed at its last sample (the extra CSV columns).
struct FirmwareSample {
  std::vector<double> q_measured;  ///< n: encoder readings (with noise)
  std::vector<double> q_dot;       ///< n: estimated velocity
  std::vector<double> q_ddot;      ///< n: estimated acceleration
  std::vector<double> command;     ///< m: u* before delay, saturation and rate limit
};

class Firmware {
 public:
  /// For `loop`'s system, setup (its hardware settings) and controller, sampled at `rate_hz`.
  Firmware(const ClosedLoop& loop, double rate_hz);

  /// The sample at time t of the true state x = (q, q_dot, beta_hat): the
  /// action to hold until the next sample. Throws SimulationFailure when the
  /// control it computes is not finite.
  const ControlAction& sample(double t, const double* x);

  const FirmwareSample& last() const { return last_; }

 private:
  const ClosedLoop& loop_;
  const idapbc_system& system_;
  std::vector<double> resolution_, noise_;
  std::optional<GaussianNoise> rng_;
  DerivativeEstimator estimator_;
  Actuator actuator_;
  FirmwareSample last_;
  ControlAction action_;
  Eigen::VectorXd p_, u0_, b0_, u_es_, u_di_;
  Eigen::MatrixXd U1_, B1_;
};

}  // namespace idapbc::runtime
