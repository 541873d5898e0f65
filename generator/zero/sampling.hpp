// Where the numeric certificate evaluates a residual: seeded random points
// with exact rational coordinates strictly inside a box of the domain.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <random>
#include <vector>

namespace idapbc {

/// A free symbol of the residual and the open interval it is sampled from.
struct SampleBox {
  GiNaC::ex symbol;
  double lo, hi;
};

/// The exact rational value of a finite double (every double is m * 2^e).
GiNaC::numeric exact_rational(double x);

/// A sequence of points in the product of the boxes, coordinate i being
/// lo_i + (hi_i - lo_i) * k / 2^20 with k odd and uniform in [1, 2^20 - 1]:
/// never on the boundary, exact, and identical for the same seed on every
/// platform (std::mt19937_64 is fully specified; the draw from its output
/// is done here, not by an implementation-defined distribution).
class PointSampler {
 public:
  PointSampler(std::vector<SampleBox> boxes, std::uint64_t seed);

  /// The next point: one coordinate per box, in box order.
  std::vector<GiNaC::numeric> next();

 private:
  std::vector<SampleBox> boxes_;
  std::mt19937_64 engine_;
};

}  // namespace idapbc
