// The partial derivatives a stiff integrator needs, emitted beside the
// controller (docs/mathematics.md §13): the plant's residual and the
// controllers' outputs differentiated by q, q_dot and beta_hat at a fixed
// q_ddot. The runtime assembles the closed loop's Jacobian from them by the
// chain rule, with the algebraic loop differentiated implicitly.
#pragma once

#include <string>
#include <vector>

#include "codegen/function_table.hpp"

namespace idapbc {

/// The functions of <system>_jacobian.hpp, in a stable order: plant,
/// standard, adaptive_paper, adaptive_matched. Output shapes beyond those of
/// function_table: "mk" (m x k), "kk" (k x k), "nmn" (n x m n: dG/dq_1 ...
/// dG/dq_n side by side).
std::vector<FunctionSpec> jacobian_table(const Verification& verification);

/// The Eigen type of a Jacobian output shape ("nn" -> "MatNN", "nmn" -> "MatNMN").
std::string jacobian_type(const std::string& shape);

}  // namespace idapbc
