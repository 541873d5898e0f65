// The right-hand side of a closed loop: controller, true plant and the
// algebraic loop between them (docs/mathematics.md §9).
#pragma once

#include <Eigen/Dense>

#include <stdexcept>
#include <string>
#include <vector>

#include "loop_solver.hpp"
#include "run_setup.hpp"
#include "system_abi.h"
#include "trajectory.hpp"

namespace idapbc::runtime {

/// Thrown when the closed loop cannot go on; what() names the time and the state.
class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the controller applies at an instant.
struct ControlAction {
  Eigen::VectorXd u;             ///< m inputs
  Eigen::VectorXd beta_hat_dot;  ///< k; zero for the standard controller
};

/// The closed loop evaluated at one instant.
struct LoopEvaluation {
  Eigen::VectorXd p;       ///< nominal momentum M(q) q_dot, as the controller measures it
  Eigen::VectorXd q_ddot;  ///< the true plant's acceleration
  ControlAction action;
};

/// One controller on the true plant (beta = the setup's beta_true). The state
/// is x = (q, q_dot, beta_hat), of size 2n + k. Evaluations reuse buffers owned
/// by the object: one ClosedLoop per run, not shared between threads.
class ClosedLoop {
 public:
  /// Loop matrices whose reciprocal condition number is below this stop the run.
  static constexpr double kMinReciprocalCondition = 1e-12;

  ClosedLoop(const idapbc_system& system, RunSetup setup, Controller controller);

  const idapbc_system& system() const { return system_; }
  const RunSetup& setup() const { return setup_; }
  Controller controller() const { return controller_; }
  int state_size() const { return 2 * system_.n + system_.k; }
  /// The rows of this run: with the firmware columns when the setup's hardware
  /// runs the firmware loop.
  RowLayout layout() const { return RowLayout(system_, setup_.hardware.firmware()); }
  /// (q0, q_dot0, beta_hat0).
  std::vector<double> initial_state() const;

  /// Controller and plant at the same instant (the last result again when
  /// (t, x) is the last call's). Standard: u = u_es + u_di and
  /// M_true q_ddot = G u + f. Adaptive: u* = u0 + U1 q_ddot and
  /// beta_hat_dot = b0 + B1 q_ddot, with the loop (M_true - G U1) q_ddot = G u0 + f
  /// solved exactly. Throws SimulationFailure on a non-finite state or result,
  /// or a loop matrix with reciprocal condition number < kMinReciprocalCondition.
  const LoopEvaluation& evaluate(double t, const double* x);

  /// The plant under a held action (sampled-data control, zero-order hold):
  /// M_true q_ddot = G u_held + f, beta_hat_dot = the held rate. Same checks.
  const LoopEvaluation& evaluate_held(double t, const double* x, const ControlAction& held);

  /// dx/dt = (q_dot, q_ddot, beta_hat_dot) of the last evaluation.
  void state_derivative(const double* x, double* dxdt) const;

  /// "q1 = 0, q2 = 1.6, q1_dot = 0, ..., beta1_hat = 0.1, ...", for messages.
  std::string describe_state(const double* x) const;

 private:
  friend class LoopJacobian;  // reads the last evaluation's G, B1 and loop factorization
  void load_plant(const double* x);
  /// The loop matrix M + A and the right-hand side f + G u for the input u.
  void load_held_plant(const double* u);
  void solve_acceleration(double t, const double* x, const char* matrix_name);
  void check_finite(double t, const double* x) const;

  const idapbc_system& system_;
  RunSetup setup_;
  Controller controller_;

  // Workspace, sized once: the right-hand side runs millions of times.
  Eigen::MatrixXd mass_, G_, U1_, B1_, loop_matrix_;
  Eigen::VectorXd f_, u0_, b0_, rhs_, u_es_, u_di_;
  LoopSolver solver_;
  LoopEvaluation evaluation_;
  // The (t, x) of the last complete evaluate(), which evaluation_ and the
  // workspace still hold.
  std::vector<double> last_x_;
  double last_t_ = 0;
  bool last_valid_ = false;
};

}  // namespace idapbc::runtime
