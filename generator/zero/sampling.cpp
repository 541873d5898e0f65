#include "zero/sampling.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace idapbc {
namespace {

constexpr int kGridBits = 20;

}  // namespace

GiNaC::numeric exact_rational(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("exact_rational: value is not finite");
  int exponent = 0;
  const double fraction = std::frexp(x, &exponent);  // x = fraction * 2^exponent, |fraction| < 1
  // 53 bits of fraction make an integer mantissa.
  const auto mantissa = static_cast<long long>(std::ldexp(fraction, 53));
  return GiNaC::numeric(mantissa) * GiNaC::numeric(2).power(exponent - 53);
}

PointSampler::PointSampler(std::vector<SampleBox> boxes, std::uint64_t seed)
    : boxes_(std::move(boxes)), engine_(seed) {}

std::vector<GiNaC::numeric> PointSampler::next() {
  const GiNaC::numeric grid = GiNaC::numeric(2).power(kGridBits);
  std::vector<GiNaC::numeric> point;
  point.reserve(boxes_.size());
  for (const SampleBox& box : boxes_) {
    // The top bits of the engine's output give an odd k in [1, 2^20 - 1].
    const std::uint64_t k = 2 * (engine_() >> (64 - kGridBits + 1)) + 1;
    const GiNaC::numeric lo = exact_rational(box.lo);
    const GiNaC::numeric hi = exact_rational(box.hi);
    point.push_back(lo + (hi - lo) * GiNaC::numeric(k) / grid);
  }
  return point;
}

}  // namespace idapbc
