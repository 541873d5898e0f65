// Seeded random points of a spec's domain, for the load-time checks that must
// not depend on how far GiNaC simplifies (symmetry of M_d, rank of G, ...).
#pragma once

#include <ginac/ginac.h>

#include <complex>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "spec/spec.hpp"

namespace idapbc {

/// `count` points drawn with a fixed seed (the same points on every run and
/// platform): coordinates inside their domains, momenta inside
/// momentum_domain, velocities and accelerations inside (-1, 1); parameters
/// and gains take their nominal values.
class NumericProbe {
 public:
  NumericProbe(const Spec& spec, std::size_t count, std::uint64_t seed = 0x1da9bcULL);

  std::size_t size() const { return points_.size(); }

  /// The value of `e` at point `i` in double precision, or nullopt when it
  /// does not evaluate to a finite number there (a pole, a free symbol).
  std::optional<std::complex<double>> value(const GiNaC::ex& e, std::size_t i) const;

  /// "q1 = 0.25, q2 = -1.3": the coordinates of point `i`, for messages.
  std::string describe(std::size_t i) const;

 private:
  std::vector<GiNaC::exmap> points_;
  std::vector<std::string> descriptions_;
};

/// True when `a` and `b` are the same expression: expand(a - b) == 0, or else
/// |a - b| <= 1e-12 max(|a|, |b|, 1) at every point of `probe` where both
/// evaluate, there being at least one such point.
bool same_expression(const GiNaC::ex& a, const GiNaC::ex& b, const NumericProbe& probe);

}  // namespace idapbc
