#include "spec/matrix_checks.hpp"

#include <Eigen/SVD>
#include <algorithm>

#include <Eigen/LU>
#include <fmt/format.h>

#include "spec/toml_access.hpp"

namespace idapbc {
namespace {

std::string entry(std::size_t i, std::size_t j) { return fmt::format("({},{})", i + 1, j + 1); }

void fail_at(const Spec& spec, const ParsedMatrix& m, std::size_t i, std::size_t j,
             const std::string& message) {
  spec.fail(loc_of(spec, *m.entries[i][j]), message);
}

/// The name of a function of `e` with `x` in its arguments, or "".
std::string function_containing(const GiNaC::ex& e, const GiNaC::ex& x) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::function>(*it) && it->has(x))
      return GiNaC::ex_to<GiNaC::function>(*it).get_name();
  return {};
}

}  // namespace

void check_symmetric(const Spec& spec, const ParsedMatrix& m, std::string_view name,
                     const NumericProbe& probe) {
  const GiNaC::matrix& a = m.matrix.value;
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = i + 1; j < a.cols(); ++j)
      if (!same_expression(a(i, j), a(j, i), probe))
        fail_at(spec, m, j, i,
                fmt::format("{} must be symmetric: entry {} is '{}' but entry {} is '{}'", name,
                            entry(i, j), m.text(i, j), entry(j, i), m.text(j, i)));
}

void check_skew(const Spec& spec, const ParsedMatrix& m, std::string_view name,
                const NumericProbe& probe) {
  const GiNaC::matrix& a = m.matrix.value;
  for (unsigned i = 0; i < a.rows(); ++i) {
    if (!same_expression(a(i, i), 0, probe))
      fail_at(spec, m, i, i,
              fmt::format("{} must be skew-symmetric: diagonal entry {} is '{}', not 0", name,
                          entry(i, i), m.text(i, i)));
    for (unsigned j = i + 1; j < a.cols(); ++j)
      if (!same_expression(a(j, i), -a(i, j), probe))
        fail_at(spec, m, j, i,
                fmt::format("{} must be skew-symmetric: entry {} is '{}', not minus entry {} '{}'",
                            name, entry(j, i), m.text(j, i), entry(i, j), m.text(i, j)));
  }
}

void check_full_column_rank(const Spec& spec, const ParsedMatrix& G, const NumericProbe& probe) {
  const GiNaC::matrix& g = G.matrix.value;
  for (std::size_t point = 0; point < probe.size(); ++point) {
    Eigen::MatrixXd values(g.rows(), g.cols());
    for (unsigned i = 0; i < g.rows(); ++i)
      for (unsigned j = 0; j < g.cols(); ++j) {
        const auto v = probe.value(g(i, j), point);
        if (!v || v->imag() != 0)
          fail_at(spec, G, i, j,
                  fmt::format("G entry {} is not a finite real number at {} (nominal parameters)",
                              entry(i, j), probe.describe(point)));
        values(i, j) = v->real();
      }
    // Singular values against a floor that is absolute below 1: an entry
    // that is zero up to rounding (sin^2 + cos^2 - 1 evaluates to 0 or to
    // 1e-17 depending on GiNaC's term order) must count as zero, which a
    // threshold relative to the largest pivot does not do.
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(values).singularValues();
    const double floor = 1e-10 * std::max(1.0, sigma.size() ? sigma[0] : 0.0);
    const auto rank = static_cast<Eigen::Index>((sigma.array() > floor).count());
    if (rank < values.cols())
      spec.fail(G.matrix.loc,
                fmt::format("G must have full column rank {} (m), but its numeric rank is {} at "
                            "{} (nominal parameters)",
                            values.cols(), rank, probe.describe(point)));
  }
}

void check_affine_in_accelerations(const Spec& spec, const ParsedMatrix& Phi,
                                   const NumericProbe& probe) {
  const GiNaC::matrix& phi = Phi.matrix.value;
  const auto& coords = spec.coordinates;
  for (unsigned i = 0; i < phi.rows(); ++i)
    for (unsigned j = 0; j < phi.cols(); ++j) {
      const auto not_affine = [&](const std::string& why) {
        fail_at(spec, Phi, i, j,
                fmt::format("Phi must be affine in the accelerations: entry {} '{}' {}", entry(i, j),
                            Phi.text(i, j), why));
      };
      for (const auto& c : coords)
        if (const std::string f = function_containing(phi(i, j), c.q_ddot); !f.empty())
          not_affine(fmt::format("has {} inside {}(...)", c.name + "_ddot", f));
      for (std::size_t a = 0; a < coords.size(); ++a)
        for (std::size_t b = a; b < coords.size(); ++b) {
          const GiNaC::ex second = phi(i, j).diff(coords[a].q_ddot).diff(coords[b].q_ddot);
          if (same_expression(second, 0, probe)) continue;
          not_affine(a == b ? fmt::format("has a nonzero second derivative in {}_ddot",
                                          coords[a].name)
                            : fmt::format("has a nonzero mixed derivative in {}_ddot and {}_ddot",
                                          coords[a].name, coords[b].name));
        }
    }
}

}  // namespace idapbc
