#include "zero/radical_split.hpp"

#include <map>
#include <vector>

#include "zero/map_operands.hpp"
#include "zero/positivity.hpp"

namespace idapbc {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

bool has_radical(const ex& e) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (is_radical(*it)) return true;
  }
  return false;
}

/// f^multiplicity, f > 0.
struct PositiveFactor {
  ex base;
  numeric multiplicity;
};

/// A polynomial as (product of positive factors) * rest.
struct SplitPolynomial {
  std::vector<PositiveFactor> positive;
  ex rest = 1;
};

// Trial division is instant below 2^31; larger constants stay whole (still
// positive, just not split into primes).
void add_prime_factors(const numeric& n, const numeric& sign, std::vector<PositiveFactor>& out) {
  if (n == 1) return;
  if (n > numeric(2147483647L)) {
    out.push_back({n, sign});
    return;
  }
  long rest = n.to_long();
  for (long p = 2; p * p <= rest; ++p) {
    long k = 0;
    for (; rest % p == 0; rest /= p) ++k;
    if (k > 0) out.push_back({numeric(p), sign * numeric(k)});
  }
  if (rest > 1) out.push_back({numeric(rest), sign});
}

void add_constant(const numeric& c, SplitPolynomial& split) {
  if (!c.is_rational()) {  // floating-point or complex: no prime structure to use
    split.rest *= c;
    return;
  }
  if (c.is_negative()) split.rest *= -1;
  add_prime_factors(abs(c).numer(), 1, split.positive);
  add_prime_factors(abs(c).denom(), -1, split.positive);
}

SplitPolynomial split_positive_factors(const ex& polynomial) {
  using namespace GiNaC;
  SplitPolynomial split;
  // factor() needs rational coefficients (a float coefficient keeps the
  // polynomial in one piece) and leaves the content in (2*L^2 + 2*q1^2).
  ex factored = polynomial;
  if (polynomial.info(info_flags::rational_polynomial) && !polynomial.is_zero()) {
    const numeric content = polynomial.integer_content();
    add_constant(content, split);
    factored = factor(expand(polynomial / content));
  }
  std::vector<ex> factors;
  if (is_a<mul>(factored)) {
    factors.assign(factored.begin(), factored.end());
  } else {
    factors.push_back(factored);
  }
  for (const ex& x : factors) {
    if (is_a<numeric>(x)) {
      add_constant(ex_to<numeric>(x), split);
      continue;
    }
    ex f = x;
    numeric k = 1;
    if (is_a<power>(x) && x.op(1).info(info_flags::posint)) {
      f = x.op(0);
      k = ex_to<numeric>(x.op(1));
    }
    const ex minus_f = expand(-f);
    if (is_provably_positive(f)) {
      split.positive.push_back({f, k});
    } else if (is_provably_positive(minus_f)) {
      split.positive.push_back({minus_f, k});
      split.rest *= pow(-1, k);
    } else {
      split.rest *= pow(f, k);
    }
  }
  split.rest = expand(split.rest);
  return split;
}

ex split_power(const ex& base, const numeric& r) {
  if (has_radical(base)) return pow(base, r);
  const ex fraction = normal(base).numer_denom();
  if (fraction.op(0).is_zero()) {  // a base that only looked nonzero
    // 0^r is 0 for r > 0 and a pole otherwise. The pole is thrown here, not
    // by pow(0, r): GiNaC does not free the power it built when its
    // evaluation throws (a leak under LeakSanitizer).
    if (r.is_positive()) return 0;
    throw GiNaC::pole_error("split_power: a zero base with a negative exponent", 0);
  }
  const SplitPolynomial numerator = split_positive_factors(fraction.op(0));
  const SplitPolynomial denominator = split_positive_factors(fraction.op(1));
  ex result = pow(numerator.rest / denominator.rest, r);
  for (const PositiveFactor& f : numerator.positive) result *= pow(f.base, f.multiplicity * r);
  for (const PositiveFactor& f : denominator.positive) result *= pow(f.base, -f.multiplicity * r);
  return result;
}

// Radicals repeat many times in a residual (sqrt(L^2 + q1^2) in every
// entry): each distinct one is factored once.
class RadicalSplitter {
 public:
  ex operator()(const ex& e) {
    if (!is_radical(e)) {
      return map_operands(e, [this](const ex& x) { return (*this)(x); });
    }
    auto cached = done_.find(e);
    if (cached != done_.end()) return cached->second;
    const ex split = split_power((*this)(e.op(0)), GiNaC::ex_to<numeric>(e.op(1)));
    done_.emplace(e, split);
    return split;
  }

 private:
  std::map<ex, ex, GiNaC::ex_is_less> done_;
};

}  // namespace

bool is_radical(const GiNaC::ex& e) {
  if (!GiNaC::is_a<GiNaC::power>(e) || !GiNaC::is_a<numeric>(e.op(1))) return false;
  const numeric& r = GiNaC::ex_to<numeric>(e.op(1));
  return r.is_rational() && !r.is_integer();
}

GiNaC::ex split_radical_bases(const GiNaC::ex& e) {
  RadicalSplitter split;
  return split(e);
}

}  // namespace idapbc
