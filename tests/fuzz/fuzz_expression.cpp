// libFuzzer harness: parse_expression alone, on arbitrary text, against a
// small symbol table (every kind of name a field can see). Reaches the
// scanner, the cost estimate and GiNaC's parser faster than the whole
// loader. Build with -DIDAPBC_FUZZ=ON (clang); scripts/fuzz.sh runs it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "spec/expression_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using idapbc::SymbolKind;
  static const idapbc::SymbolTable symbols = [] {
    idapbc::SymbolTable t;
    t.add("q1", GiNaC::realsymbol("q1"), SymbolKind::Coordinate);
    t.add("q2", GiNaC::realsymbol("q2"), SymbolKind::Coordinate);
    t.add("q1_dot", GiNaC::realsymbol("q1_dot"), SymbolKind::Velocity);
    t.add("q1_ddot", GiNaC::realsymbol("q1_ddot"), SymbolKind::Acceleration);
    t.add("p1", GiNaC::realsymbol("p1"), SymbolKind::Momentum);
    t.add("L", GiNaC::possymbol("L"), SymbolKind::Parameter);
    t.add("g", GiNaC::realsymbol("g"), SymbolKind::Parameter);
    t.add("kv", GiNaC::possymbol("kv"), SymbolKind::Gain);
    t.add("beta1", GiNaC::realsymbol("beta1"), SymbolKind::Uncertain);
    return t;
  }();
  static const idapbc::ExpressionField field{
      "F", {SymbolKind::Coordinate, SymbolKind::Velocity, SymbolKind::Acceleration,
            SymbolKind::Momentum, SymbolKind::Parameter, SymbolKind::Gain}};
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const GiNaC::ex e = idapbc::parse_expression(text, field, symbols);
    // What the loader does next with a matrix entry: evaluate at a point.
    (void)e.subs(GiNaC::lst{GiNaC::realsymbol("q1") == 1}).evalf();
  } catch (const idapbc::ExpressionError&) {
  }
  return 0;
}
