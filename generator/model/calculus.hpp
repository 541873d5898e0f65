// Small symbolic linear-algebra and calculus helpers over GiNaC matrices,
// shared by every stage that derives something from the model.
#pragma once

#include <ginac/ginac.h>

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace idapbc {

using Symbols = std::vector<GiNaC::ex>;

/// Column vector (size x 1) of the given entries.
GiNaC::matrix column(const Symbols& entries);
/// Identity matrix of size n.
GiNaC::matrix identity(std::size_t n);
/// Diagonal matrix with the given entries.
GiNaC::matrix diagonal(const Symbols& entries);
/// grad_x f as a column (df/dx_1, ..., df/dx_n)^T.
GiNaC::matrix gradient(const GiNaC::ex& f, const Symbols& x);
/// Jacobian d f / d x of a column f (rows of f by entries of x).
GiNaC::matrix jacobian(const GiNaC::matrix& f, const Symbols& x);
/// a^T b for two columns of equal length.
GiNaC::ex dot(const GiNaC::matrix& a, const GiNaC::matrix& b);
/// Applies `fn` to every entry.
GiNaC::matrix map_entries(const GiNaC::matrix& a, const std::function<GiNaC::ex(const GiNaC::ex&)>& fn);
/// Substitutes in every entry.
GiNaC::matrix subs(const GiNaC::matrix& a, const GiNaC::exmap& values);
/// a - b, entry-wise.
GiNaC::matrix minus(const GiNaC::matrix& a, const GiNaC::matrix& b);
/// Entry (i, j) of a matrix as ex.
inline GiNaC::ex at(const GiNaC::matrix& a, std::size_t i, std::size_t j = 0) { return a(i, j); }
/// Entries of a column as a vector.
Symbols entries(const GiNaC::matrix& column);
/// Symbolic inverse of a small square matrix, entries brought to normal form.
GiNaC::matrix symbolic_inverse(const GiNaC::matrix& a);

/// Numeric value of an expression after substituting `values` (must leave a real number).
double to_double(const GiNaC::ex& e, const GiNaC::exmap& values);
/// Numeric value of a matrix after substituting `values`.
Eigen::MatrixXd to_eigen(const GiNaC::matrix& a, const GiNaC::exmap& values);

/// True when `e` contains any of the symbols.
bool depends_on(const GiNaC::ex& e, const Symbols& symbols);
bool depends_on(const GiNaC::matrix& a, const Symbols& symbols);

}  // namespace idapbc
