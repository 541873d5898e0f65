#include "emit/common_numbers.hpp"

#include <functional>
#include <map>

#include "emit/code_printer.hpp"

namespace idapbc {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_exactly_a;
using GiNaC::numeric;

/// The rational number c of the term c*m, or 1.
numeric number_of(const ex& term) {
  if (is_exactly_a<numeric>(term)) return ex_to<numeric>(term);
  if (!is_exactly_a<GiNaC::mul>(term)) return 1;
  numeric c = 1;
  for (const ex& f : term)
    if (is_exactly_a<numeric>(f)) c *= ex_to<numeric>(f);
  return c;
}

class NumberSharing {
 public:
  NumberSharing(Language lang, const NameTable& names) : keys_(lang, names) {}

  ex rewrite(const ex& e) {
    if (e.nops() == 0) return e;
    const auto found = memo_.find(e);
    if (found != memo_.end()) return found->second;
    ex r = e.map(mapper_);  // operands first
    if (is_exactly_a<GiNaC::add>(r)) r = grouped(r);
    return memo_.emplace(e, r).first->second;
  }

 private:
  struct Mapper : GiNaC::map_function {
    explicit Mapper(NumberSharing* owner) : self(owner) {}
    NumberSharing* self;
    ex operator()(const ex& e) override { return self->rewrite(e); }
  };

  ex grouped(const ex& sum) {
    std::map<numeric, GiNaC::exvector, std::less<>> by_number;  // |c| -> terms
    GiNaC::exvector rest;
    for (const ex& term : sum) {
      const numeric c = abs(number_of(term));
      if (c.is_rational() && c != 1)
        by_number[c].push_back(term);
      else
        rest.push_back(term);
    }
    bool changed = false;
    for (const auto& [c, terms] : by_number) {
      if (terms.size() < 2) {
        rest.insert(rest.end(), terms.begin(), terms.end());
        continue;
      }
      GiNaC::exvector divided;
      for (const ex& t : terms) divided.push_back(t / c);
      // The sum with the sign the printer gives it: the terms' own signs
      // follow the sign GiNaC gave the sums among their factors, which
      // changes from run to run (CodePrinter::split_product).
      bool flipped;
      const ex node = detail::scaled_sum(c, keys_.canonical_sum(GiNaC::add(divided), flipped));
      rest.push_back(flipped ? -node : node);
      changed = true;
    }
    return changed ? ex(GiNaC::add(rest)) : sum;
  }

  detail::PlainPrinter keys_;
  Mapper mapper_{this};
  std::map<ex, ex, GiNaC::ex_is_less> memo_;
};

}  // namespace

std::vector<ex> take_out_numbers(const std::vector<ex>& outputs, Language lang,
                                 const NameTable& names) {
  NumberSharing sharing(lang, names);
  std::vector<ex> out;
  out.reserve(outputs.size());
  for (const ex& e : outputs) out.push_back(sharing.rewrite(e));
  return out;
}

}  // namespace idapbc
