#include "zero/pythagorean.hpp"

namespace idapbc {

GiNaC::ex fold_sin_squares(const GiNaC::ex& e) {
  const GiNaC::ex x = GiNaC::wild(0);
  if (!e.has(GiNaC::sin(x))) return e;
  // subs_options::algebraic also matches sin(x)^n for n > 2 as sin(x)^2 * sin(x)^(n-2).
  return e.subs(GiNaC::pow(GiNaC::sin(x), 2) == 1 - GiNaC::pow(GiNaC::cos(x), 2),
                GiNaC::subs_options::algebraic);
}

}  // namespace idapbc
