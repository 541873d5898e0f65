// What the libFuzzer harnesses do with one input, shared with the normal test
// suite (tests/test_fuzz_corpus.cpp runs every seed and every past finding
// through the same functions, in a plain build). Bad input must end in
// InputError (the loader) or ExpressionError (the parser); anything else
// escaping, a crash, a sanitizer report, a hang or a large allocation is a bug.
#pragma once

#include <exception>
#include <string>

#include "spec/expression_parser.hpp"
#include "spec/spec_loader.hpp"

namespace idapbc::fuzz {

/// The spec loader (toml++, the guards, every value reader and the
/// expression parser) on arbitrary bytes. True when the text loaded.
inline bool load_spec_input(const std::string& text) {
  try {
    idapbc::load_spec_text(text, "fuzz.toml");
    return true;
  } catch (const idapbc::InputError&) {
    return false;  // the expected outcome for almost every input
  }
}

/// parse_expression alone, against a small symbol table (every kind of name
/// a field can see), then what the loader does next with a matrix entry:
/// evaluate it at a point. True when the text parsed.
inline bool parse_expression_input(const std::string& text) {
  using idapbc::SymbolKind;
  static const GiNaC::realsymbol q1("q1");
  static const idapbc::SymbolTable symbols = [] {
    idapbc::SymbolTable t;
    t.add("q1", q1, SymbolKind::Coordinate);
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
  GiNaC::ex e;
  try {
    e = idapbc::parse_expression(text, field, symbols);
  } catch (const idapbc::ExpressionError&) {
    return false;
  }
  try {
    (void)e.subs(GiNaC::lst{q1 == 1}).evalf();
  } catch (const std::exception&) {
    // A pole at q1 = 1 is GiNaC's pole_error, as the loader's probe expects
    // (spec/numeric_probe.cpp).
  }
  return true;
}

}  // namespace idapbc::fuzz
