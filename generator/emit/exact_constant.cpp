#include "emit/exact_constant.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "emit/codegen_error.hpp"

namespace idapbc {
namespace {

/// Sets GiNaC's global working precision for one scope.
class DigitsScope {
 public:
  explicit DigitsScope(long digits) : saved_(GiNaC::Digits) { GiNaC::Digits = digits; }
  ~DigitsScope() { GiNaC::Digits = saved_; }
  DigitsScope(const DigitsScope&) = delete;
  DigitsScope& operator=(const DigitsScope&) = delete;

 private:
  long saved_;
};

std::string to_text(const GiNaC::ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

}  // namespace

bool is_exact_constant(const GiNaC::ex& e) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(e) || GiNaC::is_exactly_a<GiNaC::constant>(e)) return true;
  const bool composite = GiNaC::is_exactly_a<GiNaC::add>(e) || GiNaC::is_exactly_a<GiNaC::mul>(e) ||
                         GiNaC::is_exactly_a<GiNaC::power>(e) ||
                         (GiNaC::is_a<GiNaC::function>(e) && !GiNaC::is_a<GiNaC::fderivative>(e));
  if (!composite) return false;
  for (const GiNaC::ex& operand : e)
    if (!is_exact_constant(operand)) return false;
  return true;
}

double fold_constant(const GiNaC::ex& e) {
  GiNaC::numeric value;
  if (GiNaC::is_exactly_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_rational()) {
    value = GiNaC::ex_to<GiNaC::numeric>(e);  // CLN rounds exact rationals correctly
  } else {
    const DigitsScope precision(50);
    const GiNaC::ex evaluated = e.evalf();
    if (!GiNaC::is_exactly_a<GiNaC::numeric>(evaluated))
      throw CodegenError("cannot print " + to_text(e) + ": it does not evaluate to a number");
    value = GiNaC::ex_to<GiNaC::numeric>(evaluated);
  }
  if (!value.is_real()) throw CodegenError("cannot print complex number " + to_text(e));
  const double rounded = value.to_double();
  if (!std::isfinite(rounded))
    throw CodegenError("cannot print " + to_text(e) + ": its value overflows a double");
  if (rounded == 0 && !value.is_zero())
    throw CodegenError("cannot print " + to_text(e) + ": its value underflows a double to zero");
  return rounded;
}

}  // namespace idapbc
