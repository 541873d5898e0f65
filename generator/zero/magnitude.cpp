#include "zero/magnitude.hpp"

#include <stdexcept>

namespace idapbc {
namespace {

GiNaC::numeric absolute_value(const GiNaC::ex& e, const GiNaC::exmap& point) {
  const GiNaC::ex value = e.subs(point, GiNaC::subs_options::no_pattern).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(value)) {
    throw std::domain_error("magnitude: expression does not evaluate to a number");
  }
  return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(value));
}

GiNaC::numeric to_float(const GiNaC::numeric& x) { return GiNaC::ex_to<GiNaC::numeric>(x.evalf()); }

// |base|^r with |base| >= 0; 0^r is 0 for r > 0 and a pole otherwise.
GiNaC::numeric power_of_magnitude(const GiNaC::numeric& base, const GiNaC::numeric& r) {
  if (!base.is_zero()) return to_float(base.power(r));
  if (r.is_positive()) return 0;
  throw GiNaC::pole_error("magnitude: power of zero with a non-positive exponent", 0);
}

}  // namespace

GiNaC::numeric magnitude(const GiNaC::ex& e, const GiNaC::exmap& point) {
  using namespace GiNaC;
  if (is_a<numeric>(e)) return to_float(abs(ex_to<numeric>(e)));
  if (is_a<add>(e)) {
    numeric sum = 0;
    for (const ex& term : e) sum += magnitude(term, point);
    return sum;
  }
  if (is_a<mul>(e)) {
    numeric product = 1;
    for (const ex& factor : e) product *= magnitude(factor, point);
    return product;
  }
  if (is_a<power>(e) && is_a<numeric>(e.op(1))) {
    return power_of_magnitude(magnitude(e.op(0), point), ex_to<numeric>(e.op(1)));
  }
  return absolute_value(e, point);  // symbols, function calls, symbolic exponents
}

}  // namespace idapbc
