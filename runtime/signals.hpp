// The quantities recorded along a trajectory besides the state: momentum,
// input, energies, passive output, and d/dt H_d* measured against predicted.
#pragma once

#include <Eigen/Dense>

#include "closed_loop.hpp"
#include "trajectory.hpp"

namespace idapbc::runtime {

struct FirmwareSample;

/// Fills trajectory rows for one closed loop.
class RowWriter {
 public:
  explicit RowWriter(const ClosedLoop& loop);

  /// Writes the row at time t for state x = (q, q_dot, beta_hat), where `e` is
  /// the loop evaluated at (t, x):
  ///   H_d* = H_d + 1/2 sum_i (beta_i - beta_hat_i)^2 / gamma_i
  ///   measured d/dt H_d* = grad_q H_d . q_dot + (M_d^-1 p) . p_dot
  ///                        - sum_i (beta_i - beta_hat_i) beta_hat_dot_i / gamma_i
  /// with p_dot = momentum_rate(q, q_dot, q_ddot) from the plant's q_ddot; the
  /// predicted value is the table's dHd_star_dt (adaptive) or dHd_dt (standard).
  /// With the firmware loop, `firmware` is its last sample, for the firmware
  /// columns (the layout has them exactly when the loop's setup runs it).
  void write(double t, const double* x, const LoopEvaluation& e, double* row,
             const FirmwareSample* firmware = nullptr);

 private:
  const ClosedLoop& loop_;
  RowLayout layout_;
  Eigen::VectorXd y_d_, grad_q_Hd_, Md_inv_p_, p_dot_;
};

}  // namespace idapbc::runtime
