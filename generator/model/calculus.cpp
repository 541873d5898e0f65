#include "model/calculus.hpp"

#include "zero/pythagorean.hpp"

#include <sstream>
#include <stdexcept>

namespace idapbc {

using GiNaC::ex;
using GiNaC::matrix;

matrix column(const Symbols& entries) {
  matrix c(entries.size(), 1);
  for (std::size_t i = 0; i < entries.size(); ++i) c(i, 0) = entries[i];
  return c;
}

matrix identity(std::size_t n) {
  matrix a(n, n);
  for (std::size_t i = 0; i < n; ++i) a(i, i) = 1;
  return a;
}

matrix diagonal(const Symbols& entries) {
  matrix a(entries.size(), entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) a(i, i) = entries[i];
  return a;
}

matrix gradient(const ex& f, const Symbols& x) {
  matrix g(x.size(), 1);
  for (std::size_t i = 0; i < x.size(); ++i) g(i, 0) = f.diff(GiNaC::ex_to<GiNaC::symbol>(x[i]));
  return g;
}

matrix jacobian(const matrix& f, const Symbols& x) {
  matrix j(f.rows(), x.size());
  for (unsigned r = 0; r < f.rows(); ++r)
    for (std::size_t c = 0; c < x.size(); ++c)
      j(r, c) = f(r, 0).diff(GiNaC::ex_to<GiNaC::symbol>(x[c]));
  return j;
}

ex dot(const matrix& a, const matrix& b) {
  if (a.rows() != b.rows() || a.cols() != 1 || b.cols() != 1)
    throw std::logic_error("dot: expected two columns of equal length");
  ex s = 0;
  for (unsigned i = 0; i < a.rows(); ++i) s += a(i, 0) * b(i, 0);
  return s;
}

matrix map_entries(const matrix& a, const std::function<ex(const ex&)>& fn) {
  matrix r(a.rows(), a.cols());
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j) r(i, j) = fn(a(i, j));
  return r;
}

matrix subs(const matrix& a, const GiNaC::exmap& values) {
  return map_entries(a, [&](const ex& e) { return e.subs(values); });
}

matrix minus(const matrix& a, const matrix& b) { return a.sub(b); }

Symbols entries(const matrix& c) {
  Symbols out;
  for (unsigned i = 0; i < c.rows(); ++i)
    for (unsigned j = 0; j < c.cols(); ++j) out.push_back(c(i, j));
  return out;
}

matrix symbolic_inverse(const matrix& a) {
  if (a.rows() == 0) return a;
  // GiNaC's inverse() keeps the symbolic structure; normal() tames the
  // denominators so that later derivatives stay small. Folding sin^2 first
  // turns determinants such as sin^2 + cos^2 into 1 before they spread.
  const matrix folded = map_entries(a, [](const ex& e) { return GiNaC::normal(fold_sin_squares(e)); });
  return map_entries(folded.inverse(), [](const ex& e) { return GiNaC::normal(fold_sin_squares(e)); });
}

double to_double(const ex& e, const GiNaC::exmap& values) {
  const ex v = GiNaC::evalf(e.subs(values));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    throw std::runtime_error("expression does not evaluate to a real number: " +
                             [&] { std::ostringstream s; s << v; return s.str(); }());
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

Eigen::MatrixXd to_eigen(const matrix& a, const GiNaC::exmap& values) {
  Eigen::MatrixXd out(a.rows(), a.cols());
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j) out(i, j) = to_double(a(i, j), values);
  return out;
}

bool depends_on(const ex& e, const Symbols& symbols) {
  for (const ex& s : symbols)
    if (e.has(s)) return true;
  return false;
}

bool depends_on(const matrix& a, const Symbols& symbols) {
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j)
      if (depends_on(a(i, j), symbols)) return true;
  return false;
}

}  // namespace idapbc
