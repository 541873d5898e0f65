#include "emit/horner.hpp"

#include <map>
#include <string>
#include <utility>

#include "emit/code_printer.hpp"
#include "emit/exact_constant.hpp"

namespace idapbc {
namespace {

using GiNaC::ex;
using GiNaC::is_a;
using GiNaC::is_exactly_a;

/// A factor of a product and how many times it divides it: x^3 is (x, 3).
struct Factor {
  ex base;
  long multiplicity;
};

std::vector<Factor> factors_of(const ex& term) {
  const GiNaC::exvector operands =
      is_exactly_a<GiNaC::mul>(term) ? GiNaC::exvector(term.begin(), term.end()) : GiNaC::exvector{term};
  std::vector<Factor> out;
  for (const ex& f : operands) {
    // A number cannot be taken out (GiNaC distributes it over the sum again);
    // an exact constant such as sqrt(2) can.
    if (is_exactly_a<GiNaC::numeric>(f)) continue;
    if (is_exactly_a<GiNaC::power>(f) && is_exactly_a<GiNaC::numeric>(f.op(1))) {
      const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(f.op(1));
      if (n.is_pos_integer() && !is_exact_constant(f.op(0))) {
        out.push_back({f.op(0), n.to_long()});
        continue;
      }
    }
    out.push_back({f, 1});
  }
  return out;
}

class Horner {
 public:
  Horner(Language lang, const NameTable& names) : plain_(lang, names) {}

  ex rewrite(const ex& e) {
    if (is_exact_constant(e) || is_a<GiNaC::symbol>(e)) return e;
    const auto found = memo_.find(e);
    if (found != memo_.end()) return found->second;
    ex r;
    if (is_exactly_a<GiNaC::add>(e)) {
      r = nest(GiNaC::exvector(e.begin(), e.end()));
    } else if (is_exactly_a<GiNaC::mul>(e)) {
      GiNaC::exvector factors;
      for (const ex& f : e) factors.push_back(rewrite(f));
      r = GiNaC::mul(factors);
    } else if (is_exactly_a<GiNaC::power>(e)) {
      r = GiNaC::pow(rewrite(e.op(0)), e.op(1));
    } else if (is_a<GiNaC::function>(e)) {
      GiNaC::exvector arguments;
      for (const ex& a : e) arguments.push_back(rewrite(a));
      r = GiNaC::ex_to<GiNaC::function>(e).thiscontainer(arguments);
    } else {
      r = e;  // the printer reports anything else
    }
    return memo_.emplace(e, r).first->second;
  }

 private:
  /// The sum of `terms`, nested.
  ex nest(const GiNaC::exvector& terms) {
    // How many terms each factor divides.
    std::map<ex, int, GiNaC::ex_is_less> count;
    for (const ex& term : terms)
      for (const Factor& f : factors_of(term)) ++count[f.base];
    const ex* best = nullptr;
    int best_count = 0;
    for (const auto& [base, n] : count) {
      if (n < 2) continue;
      // Ties go to the factor printed first, whatever GiNaC's order.
      if (best == nullptr || n > best_count || (n == best_count && key(base) < key(*best))) {
        best = &base;
        best_count = n;
      }
    }
    if (best == nullptr) {
      GiNaC::exvector rewritten;
      for (const ex& term : terms) rewritten.push_back(rewrite_term(term));
      return GiNaC::add(rewritten);
    }
    const ex factor = *best;
    GiNaC::exvector with, without;
    for (const ex& term : terms) {
      bool divides = false;
      for (const Factor& f : factors_of(term)) divides = divides || f.base.is_equal(factor);
      if (divides)
        with.push_back(term / factor);  // only lowers an exponent of `factor`
      else
        without.push_back(term);
    }
    const ex inner = nest(with);
    const ex taken = rewrite(factor) * inner;
    return without.empty() ? taken : taken + nest(without);
  }

  /// A product with its factors rewritten (sums inside powers or calls).
  ex rewrite_term(const ex& term) {
    if (!is_exactly_a<GiNaC::mul>(term)) return rewrite(term);
    GiNaC::exvector factors;
    for (const ex& f : term) factors.push_back(rewrite(f));
    return GiNaC::mul(factors);
  }

  const std::string& key(const ex& e) { return plain_.order_key(e); }

  detail::PlainPrinter plain_;
  std::map<ex, ex, GiNaC::ex_is_less> memo_;
};

}  // namespace

std::vector<ex> horner_form(const std::vector<ex>& outputs, Language lang, const NameTable& names) {
  Horner horner(lang, names);
  std::vector<ex> out;
  out.reserve(outputs.size());
  for (const ex& e : outputs) out.push_back(horner.rewrite(e));
  return out;
}

}  // namespace idapbc
