// The Jacobian d(dx/dt)/dx of a closed loop's right-hand side, for stiff
// integrators (docs/mathematics.md §13): assembled by the chain rule from the
// generated partial derivatives of the plant and the controller, with the
// algebraic loop differentiated implicitly through the factorization the
// right-hand side already made. Systems whose table has no derivatives get
// central finite differences of the right-hand side instead.
#pragma once

#include <Eigen/Dense>

#include <cstddef>
#include <vector>

#include "closed_loop.hpp"

namespace idapbc::runtime {

class LoopJacobian {
 public:
  /// For `loop`, which it evaluates (one per run, like the loop).
  explicit LoopJacobian(ClosedLoop& loop);

  /// Whether the system's table has the generated derivatives (else the
  /// Jacobians below are finite differences).
  bool analytic() const { return analytic_; }

  /// Under continuous control at (t, x): evaluates the loop at x first.
  const Eigen::MatrixXd& continuous(double t, const double* x);

  /// Under a held action (sampled-data control, zero-order hold): the
  /// controller is constant, so only the plant contributes.
  const Eigen::MatrixXd& held(double t, const double* x, const ControlAction& action);

  /// Central finite differences of the right-hand side at (t, x), continuous
  /// (held = null) or under a held action: the fallback and the tests' reference.
  const Eigen::MatrixXd& finite_difference(double t, const double* x,
                                           const ControlAction* held = nullptr);

  /// Jacobians computed so far (either way).
  std::size_t evaluations() const { return evaluations_; }

 private:
  /// J from the loop's last evaluation; `controller` adds the controller's terms.
  void assemble(const double* x, bool controller);

  ClosedLoop& loop_;
  const int n_, m_, k_, size_;
  const bool analytic_;
  std::size_t evaluations_ = 0;
  Eigen::MatrixXd J_;
  // Workspace: r_q, r_q_dot, G_q; the controller's partials; the loop's right-hand side.
  Eigen::MatrixXd r_q_, r_q_dot_, G_q_, u_q_, u_q_dot_, u_beta_hat_, b_q_, b_q_dot_,
      b_beta_hat_, rhs_, a_x_;
  std::vector<double> shifted_, f_plus_, f_minus_;
};

}  // namespace idapbc::runtime
