#include "loop_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace idapbc::runtime {

LoopJacobian::LoopJacobian(ClosedLoop& loop)
    : loop_(loop),
      n_(loop.system().n),
      m_(loop.system().m),
      k_(loop.system().k),
      size_(loop.state_size()),
      analytic_(loop.system().plant_jacobian && loop.system().standard_jacobian &&
                loop.system().adaptive_jacobian),
      J_(Eigen::MatrixXd::Zero(size_, size_)),
      r_q_(n_, n_),
      r_q_dot_(n_, n_),
      G_q_(n_, m_ * n_),
      u_q_(m_, n_),
      u_q_dot_(m_, n_),
      u_beta_hat_(m_, k_),
      b_q_(k_, n_),
      b_q_dot_(k_, n_),
      b_beta_hat_(k_, k_),
      rhs_(n_, size_),
      a_x_(n_, size_),
      shifted_(size_),
      f_plus_(size_),
      f_minus_(size_) {}

const Eigen::MatrixXd& LoopJacobian::continuous(double t, const double* x) {
  if (!analytic_) return finite_difference(t, x);
  loop_.evaluate(t, x);
  assemble(x, true);
  return J_;
}

const Eigen::MatrixXd& LoopJacobian::held(double t, const double* x, const ControlAction& action) {
  if (!analytic_) return finite_difference(t, x, &action);
  loop_.evaluate_held(t, x, action);
  assemble(x, false);
  return J_;
}

void LoopJacobian::assemble(const double* x, bool controller) {
  ++evaluations_;
  const idapbc_system& sys = loop_.system();
  const RunSetup& setup = loop_.setup();
  const double* prm = setup.prm.data();
  const LoopEvaluation& e = loop_.evaluation_;
  const double *q = x, *q_dot = x + n_, *beta_hat = x + 2 * n_;

  // The plant's residual r = G u + f - (M + A) q_ddot by (q, q_dot) at the
  // acceleration and input of the evaluation (docs/mathematics.md §13).
  sys.plant_jacobian(q, q_dot, e.q_ddot.data(), setup.beta_true.data(), prm, r_q_.data(),
                     r_q_dot_.data(), G_q_.data());
  rhs_.setZero();
  for (int i = 0; i < n_; ++i)
    rhs_.col(i) = r_q_.col(i) + G_q_.middleCols(i * m_, m_).lazyProduct(e.action.u);
  rhs_.middleCols(n_, n_) = r_q_dot_;

  // The controller's partials at the fixed acceleration, through G: the loop
  // (M + A - G U1) q_ddot_x = r_x + G u_x, solved with the loop's factorization.
  const bool adaptive = controller && loop_.controller() == Controller::Adaptive;
  if (adaptive) {
    sys.adaptive_jacobian(setup.law, q, q_dot, e.q_ddot.data(), beta_hat, prm, u_q_.data(),
                          u_q_dot_.data(), u_beta_hat_.data(), b_q_.data(), b_q_dot_.data(),
                          b_beta_hat_.data());
  } else if (controller) {
    sys.standard_jacobian(q, q_dot, prm, u_q_.data(), u_q_dot_.data());
  }
  if (controller) {
    rhs_.leftCols(n_).noalias() += loop_.G_.lazyProduct(u_q_);
    rhs_.middleCols(n_, n_).noalias() += loop_.G_.lazyProduct(u_q_dot_);
    if (adaptive) rhs_.rightCols(k_).noalias() += loop_.G_.lazyProduct(u_beta_hat_);
  }
  loop_.solver_.solve(rhs_, a_x_);

  // d/dt (q, q_dot, beta_hat) = (q_dot, q_ddot, beta_hat_dot).
  J_.setZero();
  J_.block(0, n_, n_, n_).setIdentity();
  J_.middleRows(n_, n_) = a_x_;
  if (adaptive) {
    auto b = J_.bottomRows(k_);
    b.leftCols(n_) = b_q_;
    b.middleCols(n_, n_) = b_q_dot_;
    b.rightCols(k_) = b_beta_hat_;
    b.noalias() += loop_.B1_.lazyProduct(a_x_);
  }
}

const Eigen::MatrixXd& LoopJacobian::finite_difference(double t, const double* x,
                                                       const ControlAction* held) {
  ++evaluations_;
  // Central differences with the step that balances truncation (h^2) and
  // rounding (eps / h).
  const double step = std::cbrt(std::numeric_limits<double>::epsilon());
  std::copy(x, x + size_, shifted_.begin());
  const auto derivative = [&](std::vector<double>& out) {
    if (held)
      loop_.evaluate_held(t, shifted_.data(), *held);
    else
      loop_.evaluate(t, shifted_.data());
    loop_.state_derivative(shifted_.data(), out.data());
  };
  for (int j = 0; j < size_; ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    shifted_[j] = x[j] + h;
    derivative(f_plus_);
    shifted_[j] = x[j] - h;
    derivative(f_minus_);
    shifted_[j] = x[j];
    for (int i = 0; i < size_; ++i) J_(i, j) = (f_plus_[i] - f_minus_[i]) / (2 * h);
  }
  return J_;
}

}  // namespace idapbc::runtime
