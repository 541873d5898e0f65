#include "emit/shared_reciprocals.hpp"

#include <map>
#include <set>

#include "emit/code_printer.hpp"
#include "emit/exact_constant.hpp"

namespace idapbc {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_exactly_a;
using GiNaC::numeric;

using Exponents = std::map<ex, std::set<numeric, std::less<>>, GiNaC::ex_is_less>;

/// m when `e` is D^-m, D a sum and m a positive integer or half-integer,
/// else 0. A symbol keeps its place in the denominator: a/(b*c) is one
/// division, where reciprocals of b and c would be two.
numeric reciprocal_exponent(const ex& e) {
  if (!is_exactly_a<GiNaC::power>(e) || !is_exactly_a<numeric>(e.op(1)) ||
      !is_exactly_a<GiNaC::add>(e.op(0)) || is_exact_constant(e.op(0)))
    return 0;
  const numeric m = -ex_to<numeric>(e.op(1));
  return m.is_positive() && (2 * m).is_integer() ? m : numeric(0);
}

void collect(const ex& e, Exponents& out, std::set<ex, GiNaC::ex_is_less>& seen) {
  if (!seen.insert(e).second) return;
  const numeric m = reciprocal_exponent(e);
  if (!m.is_zero()) out[e.op(0)].insert(m);
  for (const ex& operand : e) collect(operand, out, seen);
}

struct Replace : GiNaC::map_function {
  explicit Replace(const Exponents& shared) : shared_(shared) {}
  ex operator()(const ex& e) override {
    const numeric m = reciprocal_exponent(e);
    if (!m.is_zero() && shared_.count(e.op(0)))
      return detail::reciprocal_power(e.op(0).map(*this), m);
    return e.map(*this);
  }
  const Exponents& shared_;
};

}  // namespace

std::vector<ex> share_reciprocals(const std::vector<ex>& outputs) {
  Exponents exponents;
  std::set<ex, GiNaC::ex_is_less> seen;
  for (const ex& e : outputs) collect(e, exponents, seen);
  Exponents shared;
  for (const auto& [base, ms] : exponents)
    if (ms.size() >= 2) shared.emplace(base, ms);
  if (shared.empty()) return outputs;
  Replace replace(shared);
  std::vector<ex> out;
  out.reserve(outputs.size());
  for (const ex& e : outputs) out.push_back(replace(e));
  return out;
}

}  // namespace idapbc
