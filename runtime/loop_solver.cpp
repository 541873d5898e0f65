#include "loop_solver.hpp"

#include <cmath>
#include <type_traits>

namespace idapbc::runtime {

namespace {

using DynamicLU = Eigen::FullPivLU<Eigen::MatrixXd>;

template <class M>
double l1_norm(const M& m) {
  return m.cwiseAbs().colwise().sum().maxCoeff();
}

}  // namespace

LoopSolver::LoopSolver(int n) {
  switch (n) {
    case 1: factorization_.emplace<Inverse<1>>(); break;
    case 2: factorization_.emplace<Inverse<2>>(); break;
    case 3: factorization_.emplace<Inverse<3>>(); break;
    case 4: factorization_.emplace<Inverse<4>>(); break;
    default: factorization_.emplace<DynamicLU>(n, n);
  }
}

double LoopSolver::factorize(const Eigen::MatrixXd& A) {
  return std::visit(
      [&A](auto& f) {
        using F = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<F, DynamicLU>) {
          f.compute(A);
          // FullPivLU solves around zero pivots, so its estimate stays finite
          // for a singular matrix.
          return f.isInvertible() ? f.rcond() : 0.0;
        } else {
          constexpr int N = F::RowsAtCompileTime;
          const Eigen::Map<const Eigen::Matrix<double, N, N>> a(A.data());
          bool invertible = false;
          a.computeInverseWithCheck(f, invertible, 0.0);
          if (!invertible || !f.allFinite()) return 0.0;
          return 1 / (l1_norm(a) * l1_norm(f));
        }
      },
      factorization_);
}

void LoopSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  std::visit(
      [&](const auto& f) {
        using F = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<F, DynamicLU>) {
          x = f.solve(b);
        } else {
          constexpr int N = F::RowsAtCompileTime;
          Eigen::Map<Eigen::Matrix<double, N, 1>>(x.data()).noalias() =
              f * Eigen::Map<const Eigen::Matrix<double, N, 1>>(b.data());
        }
      },
      factorization_);
}

void LoopSolver::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const {
  std::visit(
      [&](const auto& f) {
        using F = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<F, DynamicLU>) {
          X = f.solve(B);
        } else {
          X.noalias() = f.lazyProduct(B);
        }
      },
      factorization_);
}

}  // namespace idapbc::runtime
