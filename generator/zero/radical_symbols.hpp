// Part of simplify_radicals: radicals as algebraic symbols. Each base b that
// appears with fractional exponents becomes a symbol s_b standing for
// b^(1/D), D the lcm of the exponent denominators seen for b. The expression
// is then a rational function in ordinary symbols and the s_b, which
// normal() can bring to lowest terms; its numerator reduced modulo the
// relations s_b^D = b is zero exactly when the expression is zero as an
// algebraic function (for independent radicals of irreducible bases).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <vector>

namespace idapbc {

/// The radicals of one expression and their symbols.
class RadicalSymbols {
 public:
  /// Finds every base raised to a non-integer rational power in e.
  explicit RadicalSymbols(const GiNaC::ex& e);

  /// e with each b^(a/c) replaced by s_b^(a*D/c) (an integer power; valid
  /// for any b with the principal branch, since b^(a/c) = (b^(1/D))^(a*D/c)).
  GiNaC::ex substitute(const GiNaC::ex& e) const;

  /// A polynomial in the s_b reduced modulo s_b^D - b: every s_b of degree
  /// below D. Outer radicals are reduced first, as their bases may bring in
  /// inner ones.
  GiNaC::ex reduce(const GiNaC::ex& polynomial) const;

  /// e with each s_b replaced by b^(1/D).
  GiNaC::ex restore(const GiNaC::ex& e) const;

 private:
  struct Radical {
    GiNaC::ex base;             ///< b as it appears in the input
    GiNaC::ex base_in_symbols;  ///< b with its own inner radicals substituted
    GiNaC::numeric degree;      ///< D
    GiNaC::symbol root;         ///< s_b = b^(1/D)
  };

  void collect(const GiNaC::ex& e);

  std::vector<Radical> radicals_;  ///< inner radicals before those containing them
  std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index_of_base_;
};

}  // namespace idapbc
