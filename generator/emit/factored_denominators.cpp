#include "emit/factored_denominators.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "emit/code_printer.hpp"
#include "emit/exact_constant.hpp"
#include "emit/horner.hpp"

namespace idapbc {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::is_exactly_a;
using GiNaC::numeric;

// Past these sizes a numerator is left as it is: the divisions are cheap,
// but the expansions and the cost comparison grow with the number of terms.
constexpr std::size_t kMaxTerms = 400;
constexpr int kMaxDegree = 16;
constexpr std::size_t kMaxDenominatorTerms = 50;

/// Multiplications of x^n built from smaller powers, as the printer does
/// (x^(2j) = x^j*x^j, x^(2j+1) = x^(2j)*x).
long power_multiplications(long n) {
  long count = 0;
  while (n > 1) {
    n = n % 2 == 0 ? n / 2 : n - 1;
    ++count;
  }
  return count;
}

class OperationCounter {
 public:
  long total = 0;

  void visit(const ex& e) {
    if (is_a<GiNaC::symbol>(e) || is_exact_constant(e)) return;
    if (!seen_.insert(e).second) return;
    if (is_exactly_a<GiNaC::add>(e)) {
      total += static_cast<long>(e.nops()) - 1;
      for (const ex& term : e) visit(term);
    } else if (is_exactly_a<GiNaC::mul>(e)) {
      // a*b/(c*d): one operation between neighbouring factors, the
      // division being one of them; 1/(c*d) costs the division too.
      bool has_numerator = false;
      for (const ex& f : e) {
        if (is_negative_power(f)) {
          visit(GiNaC::pow(f.op(0), -f.op(1)));
        } else {
          has_numerator = true;
          visit(f);
        }
      }
      total += static_cast<long>(e.nops()) - (has_numerator ? 1 : 0);
    } else if (is_exactly_a<GiNaC::power>(e) && is_exactly_a<numeric>(e.op(1))) {
      const numeric x = ex_to<numeric>(e.op(1));
      if (x.is_negative()) {
        ++total;  // 1/b^-x
        visit(GiNaC::pow(e.op(0), -x));
      } else if (x.is_integer()) {
        total += power_multiplications(x.to_long());
        visit(e.op(0));
      } else if ((2 * x).is_integer()) {  // b^k*sqrt(b)
        const long k = ((2 * x).to_long() - 1) / 2;
        ++total;  // the square root
        visit(e.op(0));
        if (k > 0) {
          ++total;
          visit(GiNaC::pow(e.op(0), k));
        }
      } else {
        ++total;  // pow(), cbrt()
        visit(e.op(0));
      }
    } else {
      ++total;  // a call, pow() with a symbolic exponent
      for (const ex& operand : e) visit(operand);
    }
  }

  static bool is_negative_power(const ex& f) {
    return is_exactly_a<GiNaC::power>(f) && is_exactly_a<numeric>(f.op(1)) &&
           ex_to<numeric>(f.op(1)).is_negative();
  }

 private:
  std::set<ex, GiNaC::ex_is_less> seen_;
};

GiNaC::exvector product_factors(const ex& e) {
  return is_exactly_a<GiNaC::mul>(e) ? GiNaC::exvector(e.begin(), e.end()) : GiNaC::exvector{e};
}

GiNaC::exvector sum_terms(const ex& e) {
  return is_exactly_a<GiNaC::add>(e) ? GiNaC::exvector(e.begin(), e.end()) : GiNaC::exvector{e};
}

void collect_symbols(const ex& e, std::set<ex, GiNaC::ex_is_less>& out) {
  if (is_a<GiNaC::symbol>(e)) out.insert(e);
  for (const ex& operand : e) collect_symbols(operand, out);
}

class DenominatorFactoring {
 public:
  DenominatorFactoring(Language lang, const NameTable& names)
      : lang_(lang), names_(names), keys_(detail::order_language(lang), names) {}

  ex rewrite(const ex& e) {
    if (is_a<GiNaC::symbol>(e) || is_exact_constant(e)) return e;
    const auto found = memo_.find(e);
    if (found != memo_.end()) return found->second;
    ex r = e.map(mapper_);  // operands first
    if (is_exactly_a<GiNaC::mul>(r) || is_exactly_a<GiNaC::power>(r)) r = rewrite_product(r);
    return memo_.emplace(e, r).first->second;
  }

 private:
  struct Mapper : GiNaC::map_function {
    explicit Mapper(DenominatorFactoring* owner) : self(owner) {}
    DenominatorFactoring* self;
    ex operator()(const ex& e) override { return self->rewrite(e); }
  };

  long cost(const ex& e) {
    OperationCounter counter;
    for (const ex& h : horner_form({e}, lang_, names_)) counter.visit(h);
    return counter.total;
  }

  /// The factor every term of the sum B has, with its least exponent (s in
  /// s*L^2 + s*q1^2), or 1. No polynomial factorization: GiNaC's factor()
  /// of a multivariate polynomial may change form from run to run.
  static ex common_factor(const ex& B) {
    std::map<ex, numeric, GiNaC::ex_is_less> least;
    bool first = true;
    for (const ex& term : B) {
      std::map<ex, numeric, GiNaC::ex_is_less> here;
      for (const ex& f : product_factors(term)) {
        if (is_exactly_a<numeric>(f)) continue;
        const bool power = is_exactly_a<GiNaC::power>(f) && is_exactly_a<numeric>(f.op(1));
        here[power ? f.op(0) : f] += power ? ex_to<numeric>(f.op(1)) : numeric(1);
      }
      if (first) {
        least = here;
        first = false;
        continue;
      }
      for (auto it = least.begin(); it != least.end();) {
        const auto found = here.find(it->first);
        if (found == here.end() || found->second.is_negative() != it->second.is_negative()) {
          it = least.erase(it);
          continue;
        }
        if (found->second.is_positive() ? found->second < it->second : found->second > it->second)
          it->second = found->second;
        ++it;
      }
    }
    ex out = 1;
    for (const auto& [base, exponent] : least) out *= GiNaC::pow(base, exponent);
    return out;
  }

  /// `term` with the common factor of each denominator sum B taken out
  /// (sqrt(D)*L^2 + sqrt(D)*q1^2 is sqrt(D)*D, so B^-1 is D^(-3/2)).
  static ex with_factored_denominators(const ex& term) {
    ex out = 1;
    for (const ex& f : product_factors(term)) {
      if (!OperationCounter::is_negative_power(f) || !is_exactly_a<GiNaC::add>(f.op(0)) ||
          f.op(0).nops() > kMaxDenominatorTerms) {
        out *= f;
        continue;
      }
      const ex common = common_factor(f.op(0));
      if (common.is_equal(1)) {
        out *= f;
        continue;
      }
      ex rest = 0;
      for (const ex& t : f.op(0)) rest += t / common;
      out *= GiNaC::pow(common * rest, f.op(1));
    }
    return out;
  }

  /// `term` = rest * N * B^e, with B factored and the numerator N written
  /// in powers of a factor D of B when that is cheaper; otherwise `term`.
  ex rewrite_product(const ex& term) {
    const long original = cost(term);
    const ex factored = with_factored_denominators(term);
    const GiNaC::exvector factors = product_factors(factored);
    // The one sum in the numerator.
    std::size_t numerator = factors.size();
    for (std::size_t i = 0; i < factors.size(); ++i)
      if (is_exactly_a<GiNaC::add>(factors[i])) {
        if (numerator != factors.size()) return term;
        numerator = i;
      }
    if (numerator == factors.size()) return term;
    // The denominator sums in the order of their printed text (GiNaC's
    // order of factors changes from run to run).
    std::vector<std::pair<std::string, std::size_t>> denominators;
    for (std::size_t d = 0; d < factors.size(); ++d)
      if (OperationCounter::is_negative_power(factors[d]) &&
          is_exactly_a<GiNaC::add>(factors[d].op(0)))
        denominators.emplace_back(keys_.code(factors[d]).text, d);
    std::sort(denominators.begin(), denominators.end());
    for (const auto& [key, d] : denominators) {
      const ex& f = factors[d];
      ex rest = 1;
      for (std::size_t i = 0; i < factors.size(); ++i)
        if (i != d && i != numerator) rest *= factors[i];
      // D or -D, whichever prints first: GiNaC hands over either, from run
      // to run, and the digits of N are written in the one chosen.
      const ex D = f.op(0);
      const numeric e = ex_to<numeric>(f.op(1));
      // Only a radical denominator (D^(k+1/2)), whose sign the mathematics
      // fixes: under an integer power GiNaC hands over D or -D from run to
      // run, and the digits of N, written in either, print differently (the
      // pvtol Jacobian changed between runs).
      if (e.is_integer()) continue;
      const ex best = in_powers_of(factors[numerator], D, e, rest);
      if (cost(best) >= original) continue;
      // The rewritten terms may hold another denominator sum.
      GiNaC::exvector terms;
      for (const ex& t : sum_terms(best)) terms.push_back(rewrite(t));
      return GiNaC::add(terms);
    }
    return term;
  }

  /// The cheapest rest * N * D^e with N written in powers of D, over the
  /// variables of D to divide in; rest * N * D^e itself when none divides.
  ex in_powers_of(const ex& N, const ex& D, const numeric& e, const ex& rest) {
    const ex original = rest * N * GiNaC::pow(D, e);
    GiNaC::exmap repl;
    const ex expanded = N.expand();
    if (sum_terms(expanded).size() > kMaxTerms) return original;
    const ex Np = expanded.to_polynomial(repl);
    const ex Dp = D.to_polynomial(repl);
    std::set<ex, GiNaC::ex_is_less> symbols;
    collect_symbols(Dp, symbols);
    // The variables in the order of their printed text (GiNaC's own order
    // changes from run to run).
    std::vector<std::pair<std::string, ex>> variables;
    for (const ex& x : symbols) variables.emplace_back(keys_.code(x.subs(repl)).text, x);
    std::sort(variables.begin(), variables.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    ex best = original;
    long best_cost = -1;
    for (const auto& [key, x] : variables) {
      const int degree = Dp.degree(x);
      if (degree < 1 || !is_exactly_a<numeric>(Dp.lcoeff(x)) || !Np.is_polynomial(x)) continue;
      if (Np.degree(x) < degree || Np.degree(x) > kMaxDegree) continue;
      // N = c0 + D*(c1 + D*(c2 + ...)): the remainders of repeated division.
      std::vector<ex> digits;
      ex quotient = Np;
      while (!quotient.is_zero() && quotient.degree(x) >= degree) {
        digits.push_back(GiNaC::rem(quotient, Dp, x, false).expand());
        quotient = GiNaC::quo(quotient, Dp, x, false).expand();
      }
      digits.push_back(quotient);
      ex back = 0;
      for (std::size_t i = digits.size(); i-- > 0;) back = back * Dp + digits[i];
      if (!(back - Np).expand().is_zero()) continue;  // never expected: the identity is exact
      // Powers of D inside the digits (sqrt(D), say) join the exponent.
      std::map<numeric, GiNaC::exvector, std::less<>> by_exponent;
      for (std::size_t i = 0; i < digits.size(); ++i)
        for (const ex& t : sum_terms(digits[i].subs(repl))) {
          numeric exponent = e + static_cast<long>(i);
          ex stripped = 1;
          for (const ex& factor : product_factors(t)) {
            if (factor.is_equal(D)) {
              exponent += 1;
            } else if (is_exactly_a<GiNaC::power>(factor) && factor.op(0).is_equal(D) &&
                       is_exactly_a<numeric>(factor.op(1))) {
              exponent += ex_to<numeric>(factor.op(1));
            } else {
              stripped *= factor;
            }
          }
          if (!stripped.is_zero()) by_exponent[exponent].push_back(stripped);
        }
      ex candidate = 0;
      for (const auto& [exponent, terms] : by_exponent)
        candidate += rest * GiNaC::add(terms) * GiNaC::pow(D, exponent);
      const long c = cost(candidate);
      if (best_cost < 0 || c < best_cost) {
        best = candidate;
        best_cost = c;
      }
    }
    return best;
  }

  Language lang_;
  const NameTable& names_;
  detail::PlainPrinter keys_;
  Mapper mapper_{this};
  std::map<ex, ex, GiNaC::ex_is_less> memo_;
};

}  // namespace

long count_operations(const std::vector<ex>& expressions) {
  OperationCounter counter;
  for (const ex& e : expressions) counter.visit(e);
  return counter.total;
}

std::vector<ex> factor_denominators(const std::vector<ex>& outputs, Language lang,
                                    const NameTable& names) {
  DenominatorFactoring factoring(lang, names);
  std::vector<ex> out;
  out.reserve(outputs.size());
  for (const ex& e : outputs) out.push_back(factoring.rewrite(e));
  return out;
}

}  // namespace idapbc
