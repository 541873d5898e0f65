#include "check/poles.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "check/math_text.hpp"

namespace idapbc {

using GiNaC::ex;

namespace {

void collect(const ex& e, std::map<std::string, ex>& out) {
  if (GiNaC::is_exactly_a<GiNaC::power>(e)) {
    const ex& exponent = e.op(1);
    if (GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<GiNaC::numeric>(exponent).is_negative())
      out.emplace(math_text(e.op(0)), e.op(0));
  } else if (GiNaC::is_a<GiNaC::function>(e) &&
             GiNaC::ex_to<GiNaC::function>(e).get_name() == "tan") {
    const ex c = GiNaC::cos(e.op(0));
    out.emplace(math_text(c), c);
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i), out);
}

std::optional<double> value_at(const ex& d, const GiNaC::exmap& point) {
  try {
    const ex v = GiNaC::evalf(d.subs(point, GiNaC::subs_options::no_pattern));
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
      return std::nullopt;
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  } catch (const std::exception&) {  // a pole of the denominator itself
    return std::nullopt;
  }
}

}  // namespace

std::vector<ex> denominators(const std::vector<ex>& expressions, const SymbolicModel& s) {
  std::map<std::string, ex> found;  // by text: deterministic order
  for (const ex& e : expressions) collect(e, found);
  Symbols allowed = s.q;
  allowed.insert(allowed.end(), s.parameters.begin(), s.parameters.end());
  allowed.insert(allowed.end(), s.gains.begin(), s.gains.end());
  std::vector<ex> out;
  for (const auto& [text, d] : found) {
    if (!depends_on(d, s.q)) continue;
    bool only_allowed = true;
    for (auto it = d.preorder_begin(); it != d.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it) && !depends_on(*it, allowed)) only_allowed = false;
    if (only_allowed) out.push_back(d);
  }
  return out;
}

std::optional<Pole> find_pole(const std::vector<ex>& dens, const SymbolicModel& s) {
  const GiNaC::exmap nominal = s.nominal();
  std::mt19937_64 rng(0x9013);
  std::vector<GiNaC::exmap> bases;
  GiNaC::exmap center = nominal;
  for (std::size_t i = 0; i < s.n; ++i) {
    const auto& c = s.spec->coordinates[i];
    center[s.q[i]] = 0.5 * (c.lo + c.hi);
  }
  bases.push_back(center);
  for (int b = 0; b < 4; ++b) {
    GiNaC::exmap pt = nominal;
    for (std::size_t i = 0; i < s.n; ++i) {
      const auto& c = s.spec->coordinates[i];
      pt[s.q[i]] = std::uniform_real_distribution<double>(c.lo, c.hi)(rng);
    }
    bases.push_back(pt);
  }
  constexpr int kPoints = 201;
  for (const ex& d : dens) {
    for (std::size_t axis = 0; axis < s.n; ++axis) {
      if (!d.has(s.q[axis])) continue;
      const auto& c = s.spec->coordinates[axis];
      for (const GiNaC::exmap& base : bases) {
        GiNaC::exmap pt = base;
        const auto at = [&](double x) {
          pt[s.q[axis]] = x;
          return value_at(d, pt);
        };
        const auto pole_at = [&](double x) {
          Pole p{d, {}};
          pt[s.q[axis]] = x;
          for (std::size_t i = 0; i < s.n; ++i)
            p.location.emplace_back(s.q[i], GiNaC::ex_to<GiNaC::numeric>(pt[s.q[i]]).to_double());
          return p;
        };
        std::vector<double> xs, values;
        double largest = 0;
        for (int k = 0; k < kPoints; ++k) {
          // Interior points only: the domain is open, and a pole on its
          // boundary (a rod's end, say) is not inside it.
          const double x = c.lo + (c.hi - c.lo) * (k + 0.5) / kPoints;
          const std::optional<double> v = at(x);
          if (!v) return pole_at(x);  // undefined inside the domain
          xs.push_back(x);
          values.push_back(*v);
          largest = std::max(largest, std::abs(*v));
        }
        for (int k = 0; k < kPoints; ++k) {
          if (std::abs(values[k]) <= 1e-9 * largest) return pole_at(xs[k]);
          if (k > 0 && (values[k - 1] < 0) != (values[k] < 0)) {
            double lo = xs[k - 1], hi = xs[k];  // bisection on the sign change
            const bool lo_negative = values[k - 1] < 0;
            for (int step = 0; step < 60; ++step) {
              const double mid = 0.5 * (lo + hi);
              const std::optional<double> v = at(mid);
              if (!v) break;
              ((*v < 0) == lo_negative ? lo : hi) = mid;
            }
            return pole_at(0.5 * (lo + hi));
          }
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace idapbc
