#include "check/math_text.hpp"

#include "zero/expression_size.hpp"

#include <sstream>
#include <vector>

#include "emit/codegen_error.hpp"
#include "emit/expression_printer.hpp"

namespace idapbc {

namespace {

void collect_symbols(const GiNaC::ex& e, NameTable& names) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    names.emplace(e, GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    return;
  }
  for (const GiNaC::ex& operand : e) collect_symbols(operand, names);
}

}  // namespace

std::string math_text(const GiNaC::ex& e) {
  NameTable names;
  collect_symbols(e, names);
  try {
    return print_expression(e, Language::Math, names);
  } catch (const CodegenError&) {
    // A node the printer does not know (an unevaluated derivative, say):
    // GiNaC's text is still correct, only its order may vary between runs.
    std::ostringstream out;
    out << e;
    return out.str();
  }
}

GiNaC::ex readable(const GiNaC::ex& e) {
  // factor() and normal() can grow without bound on large expressions.
  if (!within_budget(e, kSimplifyBudget)) return e;
  std::vector<GiNaC::ex> forms{e};
  // Each rewriting is an identity; GiNaC may decline one (throwing) on
  // expressions it cannot treat as polynomials, and then that form is skipped.
  const auto attempt = [&](auto&& rewrite) {
    try {
      forms.push_back(rewrite());
    } catch (const std::exception&) {
    }
  };
  attempt([&] { return GiNaC::collect_common_factors(e); });
  attempt([&] {
    const GiNaC::ex fraction = GiNaC::numer_denom(e);
    return GiNaC::collect_common_factors(fraction.op(0)) / GiNaC::collect_common_factors(fraction.op(1));
  });
  attempt([&] { return GiNaC::factor(e); });
  GiNaC::ex best = e;
  std::size_t best_length = math_text(e).size();
  for (const GiNaC::ex& form : forms) {
    const std::size_t length = math_text(form).size();
    if (length < best_length) {
      best = form;
      best_length = length;
    }
  }
  return best;
}

std::string math_text(const GiNaC::matrix& a) {
  std::string out = "[";
  for (unsigned i = 0; i < a.rows(); ++i) {
    if (i) out += "; ";
    for (unsigned j = 0; j < a.cols(); ++j) out += (j ? ", " : "") + math_text(a(i, j));
  }
  return out + "]";
}

}  // namespace idapbc
