#include "check/math_text.hpp"

#include <sstream>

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

std::string math_text(const GiNaC::matrix& a) {
  std::string out = "[";
  for (unsigned i = 0; i < a.rows(); ++i) {
    if (i) out += "; ";
    for (unsigned j = 0; j < a.cols(); ++j) out += (j ? ", " : "") + math_text(a(i, j));
  }
  return out + "]";
}

}  // namespace idapbc
