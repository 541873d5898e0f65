#include "emit/shared_reciprocals.hpp"

#include <iterator>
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

class ReciprocalSharing {
 public:
  ReciprocalSharing(Language lang, const NameTable& names) : keys_(lang, names) {}

  std::vector<ex> rewrite(const std::vector<ex>& outputs) {
    for (const ex& e : outputs) collect(e);
    for (auto it = exponents_.begin(); it != exponents_.end();)
      it = it->second.size() >= 2 ? std::next(it) : exponents_.erase(it);
    if (exponents_.empty()) return outputs;
    std::vector<ex> out;
    out.reserve(outputs.size());
    for (const ex& e : outputs) out.push_back(replace_(e));
    return out;
  }

 private:
  /// The base of the negative power `e` as shared, and whether it is the
  /// negated sum (then D^-m is (-1)^m times the power of the base).
  ex base_of(const ex& e, bool& flipped) {
    flipped = false;
    if (!ex_to<numeric>(e.op(1)).is_integer()) return e.op(0);
    return keys_.canonical_sum(e.op(0), flipped);
  }

  void collect(const ex& e) {
    if (!seen_.insert(e).second) return;
    const numeric m = reciprocal_exponent(e);
    if (!m.is_zero()) {
      bool flipped;
      exponents_[base_of(e, flipped)].insert(m);
    }
    for (const ex& operand : e) collect(operand);
  }

  struct Replace : GiNaC::map_function {
    explicit Replace(ReciprocalSharing* owner) : self(owner) {}
    ReciprocalSharing* self;
    ex operator()(const ex& e) override {
      const numeric m = reciprocal_exponent(e);
      if (m.is_zero()) return e.map(*this);
      bool flipped;
      const ex base = self->base_of(e, flipped);
      if (!self->exponents_.count(base)) return e.map(*this);
      const ex r = detail::reciprocal_power(base.map(*this), m);
      return flipped && !m.is_even() ? -r : r;
    }
  };

  detail::PlainPrinter keys_;
  Exponents exponents_;
  std::set<ex, GiNaC::ex_is_less> seen_;
  Replace replace_{this};
};

}  // namespace

std::vector<ex> share_reciprocals(const std::vector<ex>& outputs, Language lang,
                                  const NameTable& names) {
  return ReciprocalSharing(lang, names).rewrite(outputs);
}

}  // namespace idapbc
