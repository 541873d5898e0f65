#include "emit/expression_printer.hpp"

#include "emit/code_printer.hpp"

namespace idapbc {

std::string print_expression(const GiNaC::ex& e, Language lang, const NameTable& names) {
  detail::PlainPrinter printer(lang, names);
  return printer.code(e).text;
}

}  // namespace idapbc
