// Shared by the tests of the code printer's passes (test_cse, test_factored,
// test_horner): five symbols and their names, and the printed straight-line
// code read back with GiNaC's parser, so a test can check what the code
// computes rather than how it is spelled.
#pragma once

#include <catch2/catch.hpp>
#include <ginac/ginac.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "emit/language.hpp"
#include "emit/straight_line.hpp"

namespace emit_test {

inline const GiNaC::symbol a("a"), b("b"), c("c"), x("x"), y("y");

inline const idapbc::NameTable& names() {
  static const idapbc::NameTable table = {{a, "a"}, {b, "b"}, {c, "c"}, {x, "x"}, {y, "y"}};
  return table;
}

/// How many times `what` occurs in `text`.
inline std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// All code of a straight line, temps and outputs.
inline std::string all_text(const idapbc::StraightLine& code) {
  std::string text;
  for (const auto& [name, value] : code.temps) text += name + " = " + value + ";\n";
  for (const std::string& o : code.outputs) text += o + ";\n";
  return text;
}

/// Reads the printed C++ back as GiNaC expressions, temps first: what the
/// code computes, as a function of the symbols. Throws if a temp is read
/// before it is defined (the parser does not know it yet).
inline std::vector<GiNaC::ex> read_back(const idapbc::StraightLine& code) {
  GiNaC::symtab table = {{"a", a}, {"b", b}, {"c", c}, {"x", x}, {"y", y}};
  const auto parse = [&](std::string text) {
    text = std::regex_replace(text, std::regex("std::"), "");
    GiNaC::parser reader(table, true);  // strict: an unknown name is an error
    return reader(text);
  };
  for (const auto& [name, value] : code.temps) table[name] = parse(value);
  std::vector<GiNaC::ex> values;
  for (const std::string& o : code.outputs) values.push_back(parse(o));
  return values;
}

/// True when `got` and `want` agree to `tolerance` relative at 20 points
/// drawn with `seed`, a, b, c, x, y in [0.5, 2] (inside every domain the
/// tests use).
inline bool same_values(const std::vector<GiNaC::ex>& got, const std::vector<GiNaC::ex>& want,
                        double tolerance, unsigned seed) {
  if (got.size() != want.size()) return false;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  for (int n = 0; n < 20; ++n) {
    GiNaC::exmap point;
    for (const GiNaC::symbol& s : {a, b, c, x, y}) point[s] = u(rng);
    for (std::size_t i = 0; i < got.size(); ++i) {
      const double g = GiNaC::ex_to<GiNaC::numeric>(got[i].subs(point).evalf()).to_double();
      const double w = GiNaC::ex_to<GiNaC::numeric>(want[i].subs(point).evalf()).to_double();
      if (std::abs(g - w) > tolerance * std::max(1.0, std::abs(w))) {
        UNSCOPED_INFO("output " << i << ": got " << g << ", want " << w << " from " << want[i]);
        return false;
      }
    }
  }
  return true;
}

}  // namespace emit_test
