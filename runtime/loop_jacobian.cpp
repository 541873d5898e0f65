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
  // Plain loops on the raw column-major arrays, summing in index order as
  // Eigen's lazy products do: Eigen's dynamic-size blocks cost about 2,800
  // instructions per Jacobian of the ball and beam (callgrind), a stiff
  // method asks for one per step.
  const int n = n_, m = m_, k = k_;
  const double* u = e.action.u.data();
  const double *G = loop_.G_.data(), *G_q = G_q_.data();
  double* r = rhs_.data();  // n x size
  // sum_l a[l * a_stride] b[l * b_stride], l < size.
  const auto dot = [](const double* a, int a_stride, const double* b, int b_stride, int size) {
    double sum = 0;
    if (size > 0) sum = a[0] * b[0];
    for (int l = 1; l < size; ++l) sum += a[l * a_stride] * b[l * b_stride];
    return sum;
  };
  for (int i = 0; i < n; ++i)
    for (int row = 0; row < n; ++row)
      r[row + i * n] = r_q_(row, i) + dot(G_q + row + i * m * n, n, u, 1, m);
  for (int i = 0; i < n; ++i)
    for (int row = 0; row < n; ++row) r[row + (n + i) * n] = r_q_dot_(row, i);
  for (int i = 0; i < k; ++i)
    for (int row = 0; row < n; ++row) r[row + (2 * n + i) * n] = 0;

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
  // r[:, first + j] += G u_x[:, j] for the m x columns partial u_x.
  const auto add_through_G = [&](const Eigen::MatrixXd& u_x, int first) {
    for (int j = 0; j < u_x.cols(); ++j)
      for (int row = 0; row < n; ++row)
        r[row + (first + j) * n] += dot(G + row, n, u_x.data() + j * m, 1, m);
  };
  if (controller) {
    add_through_G(u_q_, 0);
    add_through_G(u_q_dot_, n);
    if (adaptive) add_through_G(u_beta_hat_, 2 * n);
  }
  loop_.solver_.solve(rhs_, a_x_);

  // d/dt (q, q_dot, beta_hat) = (q_dot, q_ddot, beta_hat_dot).
  double* J = J_.data();  // size x size
  const int size = size_;
  const double* a = a_x_.data();  // n x size
  for (int j = 0; j < size; ++j) {
    double* column = J + j * size;
    for (int row = 0; row < n; ++row) column[row] = j == n + row ? 1 : 0;
    for (int row = 0; row < n; ++row) column[n + row] = a[row + j * n];
    for (int i = 0; i < k; ++i) column[2 * n + i] = 0;
  }
  if (adaptive) {
    const double* B1 = loop_.B1_.data();  // k x n
    for (int j = 0; j < size; ++j) {
      const Eigen::MatrixXd& b_x = j < n ? b_q_ : j < 2 * n ? b_q_dot_ : b_beta_hat_;
      const int c = j < n ? j : j < 2 * n ? j - n : j - 2 * n;
      for (int i = 0; i < k; ++i)
        J[2 * n + i + j * size] = b_x(i, c) + dot(B1 + i, k, a + j * n, 1, n);
    }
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
