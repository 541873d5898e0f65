// The small dense linear systems of the algebraic loop, solved with their
// reciprocal condition number.
#pragma once

#include <Eigen/Dense>

#include <variant>

namespace idapbc::runtime {

/// Factorizes n x n matrices and solves with them, reporting the reciprocal
/// condition number in the 1-norm, rcond = 1 / (|A|_1 |A^-1|_1): the quantity
/// Eigen's FullPivLU::rcond estimates, here exact up to n = 4.
class LoopSolver {
 public:
  explicit LoopSolver(int n);

  /// Factorizes `A` (n x n) and returns its reciprocal condition number, 0 for
  /// a singular matrix. Sizes up to 4 use Eigen's closed-form fixed-size
  /// inverse (no heap, a few dozen flops: this runs at every right-hand-side
  /// evaluation); larger ones FullPivLU and its rcond estimate.
  double factorize(const Eigen::MatrixXd& A);

  /// x = A^-1 b for the last factorized A.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  /// X = A^-1 B for the last factorized A and B with n rows (the Jacobian's
  /// implicit differentiation of the loop, loop_jacobian.hpp).
  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const;

 private:
  template <int N>
  using Inverse = Eigen::Matrix<double, N, N>;
  std::variant<Inverse<1>, Inverse<2>, Inverse<3>, Inverse<4>, Eigen::FullPivLU<Eigen::MatrixXd>>
      factorization_;
};

}  // namespace idapbc::runtime
