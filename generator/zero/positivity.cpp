#include "zero/positivity.hpp"

#include <algorithm>

namespace idapbc {
namespace {

using GiNaC::ex;

template <class Predicate>
bool all_operands(const ex& e, Predicate holds) {
  return std::all_of(e.begin(), e.end(), holds);
}

bool is_even_integer(const ex& e) { return e.info(GiNaC::info_flags::even); }

bool is_real_number(const ex& e) {
  return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_real();
}

// Elementary functions that map the real line (where defined) into itself.
bool is_real_on_reals(const ex& e) {
  using namespace GiNaC;
  return is_ex_the_function(e, sin) || is_ex_the_function(e, cos) || is_ex_the_function(e, tan) ||
         is_ex_the_function(e, sinh) || is_ex_the_function(e, cosh) ||
         is_ex_the_function(e, tanh) || is_ex_the_function(e, exp) || is_ex_the_function(e, atan) ||
         is_ex_the_function(e, asinh);
}

}  // namespace

bool is_provably_real(const ex& e) {
  using namespace GiNaC;
  if (is_a<numeric>(e)) return is_real_number(e);
  if (is_a<symbol>(e) || is_a<constant>(e)) return e.info(info_flags::real);
  if (is_a<add>(e) || is_a<mul>(e)) return all_operands(e, is_provably_real);
  if (is_a<power>(e)) {
    const ex& base = e.op(0);
    const ex& exponent = e.op(1);
    if (exponent.info(info_flags::integer)) return is_provably_real(base);
    return is_provably_real(exponent) && is_provably_nonnegative(base);
  }
  if (is_ex_the_function(e, abs)) return true;
  if (is_ex_the_function(e, log)) return is_provably_positive(e.op(0));
  if (is_real_on_reals(e)) return is_provably_real(e.op(0));
  return false;
}

bool is_provably_nonnegative(const ex& e) {
  using namespace GiNaC;
  if (is_a<numeric>(e)) return is_real_number(e) && ex_to<numeric>(e) >= 0;
  if (is_a<symbol>(e) || is_a<constant>(e)) {
    return e.info(info_flags::nonnegative) || e.info(info_flags::positive);
  }
  if (is_a<add>(e) || is_a<mul>(e)) return all_operands(e, is_provably_nonnegative);
  if (is_a<power>(e)) {
    const ex& base = e.op(0);
    const ex& exponent = e.op(1);
    if (is_even_integer(exponent)) return is_provably_real(base);
    return is_provably_real(exponent) && is_provably_nonnegative(base);
  }
  if (is_ex_the_function(e, abs)) return true;
  return is_provably_positive(e);  // exp, cosh
}

bool is_provably_positive(const ex& e) {
  using namespace GiNaC;
  // GiNaC's own flag is conservative (L^2 + q1^2 is not positive to it), but
  // whatever it does assert is true.
  if (e.info(info_flags::positive)) return true;
  if (is_a<numeric>(e) || is_a<symbol>(e) || is_a<constant>(e)) return false;
  if (is_a<add>(e)) {
    return all_operands(e, is_provably_nonnegative) &&
           std::any_of(e.begin(), e.end(), is_provably_positive);
  }
  if (is_a<mul>(e)) return all_operands(e, is_provably_positive);
  if (is_a<power>(e)) return is_provably_real(e.op(1)) && is_provably_positive(e.op(0));
  if (is_ex_the_function(e, exp) || is_ex_the_function(e, cosh)) {
    return is_provably_real(e.op(0));
  }
  return false;
}

}  // namespace idapbc
