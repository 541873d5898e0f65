#include "zero/radical_symbols.hpp"

#include "zero/map_operands.hpp"
#include "zero/radical_split.hpp"

namespace idapbc {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// p with s^k (k >= D) rewritten as b^(k div D) * s^(k mod D).
ex reduce_degree(const ex& p, const GiNaC::symbol& s, int degree, const ex& base) {
  const int top = p.degree(s);
  if (top < degree) return p;
  ex reduced = 0;
  for (int k = p.ldegree(s); k <= top; ++k) {
    const ex c = p.coeff(s, k);
    if (!c.is_zero()) reduced += c * pow(base, k / degree) * pow(s, k % degree);
  }
  return expand(reduced);
}

}  // namespace

RadicalSymbols::RadicalSymbols(const ex& e) {
  collect(e);
  // Only now are all degrees known; inner radicals come first, so each base
  // is rewritten in terms of symbols that already exist.
  for (Radical& radical : radicals_) radical.base_in_symbols = substitute(radical.base);
}

void RadicalSymbols::collect(const ex& e) {
  if (!is_radical(e)) {
    for (const ex& operand : e) collect(operand);
    return;
  }
  const ex& base = e.op(0);
  collect(base);  // inner radicals first
  const numeric denominator = GiNaC::ex_to<numeric>(e.op(1)).denom();
  auto found = index_of_base_.find(base);
  if (found == index_of_base_.end()) {
    index_of_base_.emplace(base, radicals_.size());
    radicals_.push_back({base, base, denominator, GiNaC::symbol()});
  } else {
    Radical& radical = radicals_[found->second];
    radical.degree = GiNaC::lcm(radical.degree, denominator);
  }
}

ex RadicalSymbols::substitute(const ex& e) const {
  if (is_radical(e)) {
    auto found = index_of_base_.find(e.op(0));
    if (found != index_of_base_.end()) {
      const Radical& radical = radicals_[found->second];
      return pow(radical.root, GiNaC::ex_to<numeric>(e.op(1)) * radical.degree);
    }
  }
  return map_operands(e, [this](const ex& x) { return substitute(x); });
}

ex RadicalSymbols::reduce(const ex& polynomial) const {
  ex reduced = expand(polynomial);
  for (auto it = radicals_.rbegin(); it != radicals_.rend(); ++it) {
    reduced = reduce_degree(reduced, it->root, it->degree.to_int(), it->base_in_symbols);
  }
  return reduced;
}

ex RadicalSymbols::restore(const ex& e) const {
  GiNaC::exmap radical_of_root;
  for (const Radical& radical : radicals_) {
    radical_of_root.emplace(radical.root, pow(radical.base, numeric(1) / radical.degree));
  }
  return e.subs(radical_of_root, GiNaC::subs_options::no_pattern);
}

}  // namespace idapbc
