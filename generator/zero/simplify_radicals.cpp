#include "zero/simplify_radicals.hpp"

#include <stdexcept>

#include "zero/function_atoms.hpp"
#include "zero/pythagorean.hpp"
#include "zero/radical_split.hpp"
#include "zero/radical_symbols.hpp"

namespace idapbc {

namespace {

GiNaC::ex simplify_once(const GiNaC::ex& e) {
  using GiNaC::ex;
  try {
    FunctionAtoms atoms(simplify_radicals);
    const ex split = split_radical_bases(atoms.atomize(fold_sin_squares(e)));
    const RadicalSymbols radicals(split);
    const ex fraction = GiNaC::normal(radicals.substitute(split)).numer_denom();
    const ex numerator = radicals.reduce(fraction.op(0));
    if (numerator.is_zero()) return 0;
    const ex denominator = radicals.reduce(fraction.op(1));
    if (denominator.is_zero()) return e;  // undefined everywhere: nothing to simplify
    return atoms.restore(radicals.restore(GiNaC::normal(numerator / denominator)));
  } catch (const std::exception&) {
    return e;  // keep the input; the numeric certificate will decide
  }
}

}  // namespace

GiNaC::ex simplify_radicals(const GiNaC::ex& e) {
  // normal() multiplies sines together again after fold_sin_squares, so a
  // result with sines gets another pass (rarely more than one is needed).
  GiNaC::ex result = simplify_once(e);
  for (int pass = 0; pass < 3 && !result.is_zero() && result.has(GiNaC::sin(GiNaC::wild())); ++pass) {
    const GiNaC::ex again = simplify_once(result);
    if (again.is_equal(result)) break;
    result = again;
  }
  return result;
}

}  // namespace idapbc
