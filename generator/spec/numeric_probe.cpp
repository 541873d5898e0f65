#include "spec/numeric_probe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace idapbc {
namespace {

/// splitmix64: tiny, portable and fully specified, unlike the std
/// distributions whose output differs between standard libraries.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}

  /// Uniform in the open interval (lo, hi).
  double uniform(double lo, double hi) {
    state_ += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    const double u = (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }

 private:
  std::uint64_t state_;
};

}  // namespace

NumericProbe::NumericProbe(const Spec& spec, std::size_t count, std::uint64_t seed) {
  SplitMix random(seed);
  for (std::size_t i = 0; i < count; ++i) {
    GiNaC::exmap point;
    std::string description;
    for (const auto& c : spec.coordinates) {
      const double q = random.uniform(c.lo, c.hi);
      point[c.q] = GiNaC::numeric(q);
      point[c.q_dot] = GiNaC::numeric(random.uniform(-1, 1));
      point[c.q_ddot] = GiNaC::numeric(random.uniform(-1, 1));
      description += fmt::format("{}{} = {:.6g}", description.empty() ? "" : ", ", c.name, q);
    }
    for (const auto& p : spec.momenta) point[p] = GiNaC::numeric(random.uniform(spec.p_lo, spec.p_hi));
    for (const Constant* c : spec.prm_constants()) point[c->symbol] = GiNaC::numeric(c->value);
    points_.push_back(std::move(point));
    descriptions_.push_back(std::move(description));
  }
}

std::optional<std::complex<double>> NumericProbe::value(const GiNaC::ex& e, std::size_t i) const {
  try {
    const GiNaC::ex v = e.subs(points_.at(i)).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nullopt;
    const auto& number = GiNaC::ex_to<GiNaC::numeric>(v);
    const std::complex<double> z(number.real().to_double(), number.imag().to_double());
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) return std::nullopt;
    return z;
  } catch (const std::exception&) {
    return std::nullopt;  // a pole at this point (GiNaC::pole_error and kin)
  }
}

std::string NumericProbe::describe(std::size_t i) const { return descriptions_.at(i); }

bool same_expression(const GiNaC::ex& a, const GiNaC::ex& b, const NumericProbe& probe) {
  if ((a - b).expand().is_zero()) return true;
  std::size_t compared = 0;
  for (std::size_t i = 0; i < probe.size(); ++i) {
    const auto va = probe.value(a, i);
    const auto vb = probe.value(b, i);
    if (!va || !vb) continue;
    const double scale = std::max({std::abs(*va), std::abs(*vb), 1.0});
    if (std::abs(*va - *vb) > 1e-12 * scale) return false;
    ++compared;
  }
  return compared > 0;
}

}  // namespace idapbc
