// Part of simplify_radicals: function calls become plain symbols so that
// normal() and factor() see polynomials, and come back afterwards.
#pragma once

#include <ginac/ginac.h>

#include <functional>

namespace idapbc {

/// Replaces every function call and constant (sin(q2), asinh(q1/L), Pi) by a
/// fresh symbol, the same symbol for the same call, and restores them. An
/// atom is a possymbol when the call is provably positive (exp(q1)), a
/// realsymbol when it is provably real (sin(q2)), a plain symbol otherwise,
/// so that sign reasoning on the atomized expression stays valid.
class FunctionAtoms {
 public:
  /// Maps function arguments before the call is atomized (e.g. simplifies them).
  using ArgumentMap = std::function<GiNaC::ex(const GiNaC::ex&)>;

  explicit FunctionAtoms(ArgumentMap map_argument);

  /// e with every call f(args) replaced by its atom, args mapped first.
  GiNaC::ex atomize(const GiNaC::ex& e);

  /// e with every atom replaced by the call it stands for.
  GiNaC::ex restore(const GiNaC::ex& e) const;

 private:
  GiNaC::ex atom_for(const GiNaC::ex& call);

  ArgumentMap map_argument_;
  GiNaC::exmap atom_of_call_;
  GiNaC::exmap call_of_atom_;
};

}  // namespace idapbc
