// Issue 12: what a spec may ask for is bounded before GiNaC or toml++ see it.
// The limits of spec/input_limits.hpp, the guard against toml++ 3.3's
// unreachable code (spec/toml_guard.hpp) and the macro names a user name must
// avoid (spec/identifiers.hpp), each at and just past its edge.
#include <catch2/catch.hpp>

#include <cstdio>
#include <set>
#include <string>

#include "spec/expression_parser.hpp"
#include "spec/identifiers.hpp"
#include "spec/input_limits.hpp"
#include "spec/spec_loader.hpp"
#include "spec/toml_guard.hpp"

using namespace idapbc;

namespace {

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

/// What parse_expression refused, as {offset, message}; {npos, ""} when it
/// accepted the text.
struct Refusal {
  std::size_t offset = std::string::npos;
  std::string message;
};

Refusal refusal(const std::string& text) {
  SymbolTable symbols;
  symbols.add("x", GiNaC::realsymbol("x"), SymbolKind::Coordinate);
  symbols.add("y", GiNaC::realsymbol("y"), SymbolKind::Coordinate);
  symbols.add("L", GiNaC::possymbol("L"), SymbolKind::Parameter);
  try {
    parse_expression(text, ExpressionField{"V", {SymbolKind::Coordinate, SymbolKind::Parameter}},
                     symbols);
  } catch (const ExpressionError& e) {
    return {e.offset(), e.what()};
  }
  return {};
}

bool accepted(const std::string& text) {
  const Refusal r = refusal(text);
  INFO(text.substr(0, 200) << ": " << r.message);
  return r.offset == std::string::npos;
}

}  // namespace

TEST_CASE("nesting: 100 levels of parentheses or calls load, the 101st '(' is refused") {
  CHECK(accepted(repeat("(", 100) + "x" + repeat(")", 100)));
  CHECK(accepted(repeat("sin(", 100) + "x" + repeat(")", 100)));
  const Refusal parens = refusal(repeat("(", 10000) + "x" + repeat(")", 10000));
  CHECK(parens.offset == 100);
  CHECK(parens.message == "parentheses and function calls nested deeper than 100 levels");
  const Refusal calls = refusal(repeat("sin(", 3000) + "x" + repeat(")", 3000));
  CHECK(calls.offset == 100 * 4 + 3);  // the '(' of the 101st sin
  CHECK(calls.message == parens.message);
  // Mixed, and counted per level, not in total.
  CHECK(accepted(repeat("(x + ", 60) + repeat("cos(", 40) + "x" + repeat(")", 100)));
  CHECK(accepted(repeat("(x) + ", 5000) + "x"));
}

TEST_CASE("length: an expression of 64 KiB loads, one byte more is refused") {
  std::string text = "x";
  while (text.size() + 4 <= limits::kExpressionBytes) text += " + x";
  text += std::string(limits::kExpressionBytes - text.size(), ' ');
  REQUIRE(text.size() == limits::kExpressionBytes);
  CHECK(accepted(text));
  const Refusal r = refusal(text + " ");
  CHECK(r.offset == 0);
  CHECK(r.message == "V is 65537 bytes long; the limit is 65536 (64 KiB)");
}

TEST_CASE("exponents: a constant exponent is at most 100 in magnitude, pointed at") {
  CHECK(accepted("x^100"));
  CHECK(accepted("x^(-100)"));
  CHECK(accepted("(L^2 + x^2)^(3/2)"));
  CHECK(accepted("pow(x, 2*50)"));
  const Refusal big = refusal("x^10000000000");
  CHECK(big.offset == 2);
  CHECK(big.message == "the exponent of a power in V must be at most 100 in magnitude, got 1e+10");
  CHECK(refusal("x^101").message ==
        "the exponent of a power in V must be at most 100 in magnitude, got 101");
  CHECK(refusal("pow(x, -(101))").offset == 9);
  // An exponent computed from numbers is bounded as well: 2^(10^10) would
  // take GiNaC 1.2 GB and minutes to compute exactly.
  CHECK(refusal("2^(10^10)").offset == 3);
  CHECK(refusal("x^(exp(10))").message ==
        "the exponent of a power in V must be at most 100 in magnitude, got 22026.5");
}

TEST_CASE("expansion: degree and number of terms are estimated and bounded") {
  CHECK(accepted("(x + y + L + 1)^10"));  // C(13, 3) = 286 terms
  const Refusal terms = refusal("(x + y + L + 1)^60");
  CHECK(terms.offset == 16);
  CHECK(terms.message == "V would have about 39711 terms if expanded; the limit is 5000");
  CHECK(accepted("(x^10)^20"));
  const Refusal degree = refusal("(x^10)^30");
  CHECK(degree.message == "V would have degree about 300 if expanded; the limit is 200");
  CHECK(degree.offset == 7);
  // A product of sums multiplies their terms.
  CHECK(refusal(repeat("(x + y + L + 2)*", 7) + "x").message ==
        "V would have about 16384 terms if expanded; the limit is 5000");
}

TEST_CASE("constants: at most 10000 digits") {
  CHECK(accepted("(2^100)^100*x"));  // 3011 digits
  const Refusal r = refusal("((2^100)^100)^100*x");
  CHECK(r.message == "a constant in V would have about 301030 digits; the limit is 10000");
  CHECK(r.offset == 14);
}

TEST_CASE("exponentials: exp, sinh, cosh and x^y nest at most 2 deep") {
  CHECK(accepted("exp(exp(x))"));
  CHECK(accepted("sinh(x)*cosh(x) + exp(-x^2)"));
  CHECK(accepted("x^y + exp(x^2)"));
  const std::string message = "V nests exponentials (exp, sinh, cosh, x^y) 3 deep; the limit is 2";
  CHECK(refusal("exp(exp(exp(x)))").message == message);
  CHECK(refusal("cosh(sinh(exp(x)))").message == message);
  CHECK(refusal("x^(y^(x^y))").message == message);
  CHECK(refusal("exp(x^(exp(y)))").message == message);
}

TEST_CASE("the spec file: at most 1 MiB") {
  const std::string text = "# " + std::string(limits::kSpecBytes, 'x') + "\n";
  try {
    load_spec_text(text, "big.toml");
    FAIL("loaded");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "big.toml: error: the spec is 1048579 bytes long; the limit is 1048576 bytes (1 MiB)");
  }
}

// ------------------------------------------------------------ toml++ guard

TEST_CASE("toml guard: non-ASCII where toml++ 3.3 asks whether it is whitespace") {
  struct Case {
    std::string text;
    std::size_t offset;
    std::string what;
  };
  const std::string outside = "non-ASCII character U+016E outside a string or comment";
  const std::vector<Case> refused = {
      {"\xC5\xAEQ==2", 0, outside},                               // the input
      {"x = 1\xC5\xAE\n", 5, outside},                            // after a value
      {"\"a\"\xC5\xAE = 1\n", 3, outside},                        // after a quoted key
      {"a = 1 \xE3\x80\x81\n", 6, "non-ASCII character U+3001 outside a string or comment"},
      {"a = \"\\\"\" \xC5\xAE\n", 9, outside},                    // \" does not end the string
      {"a = \"\"\"x\\\xC5\xAE\"\"\"\n", 9,
       "invalid escape: a backslash followed by U+016E"},
      {"a = \"\"\"x\\\n   \xC5\xAE\"\"\"\n", 13,
       "a non-ASCII character cannot start a line continued by a line-ending backslash "
       "(toml++ 3.3 mishandles it); put an ASCII character before it"},
      {"a = \"\"\"x\"\"\"\" \xC5\xAE\n", 13, outside},              // """x"""" ends at the 4th quote
      {"a = '''x''' \xC5\xAE\n", 12, outside},
      {"a = 1\n\xC5\n", 6, "invalid UTF-8 (byte 0xc5)"},
      {"a = \"\xC0\xAF\"\n", 5, "invalid UTF-8 (byte 0xc0)"},     // overlong '/'
      {"a = \"\xED\xA0\x80\"\n", 5, "invalid UTF-8 (byte 0xed)"},  // a surrogate
      // A quote right after a bare value is not a string to toml++ (found by
      // tests/fuzz: toml++ reached its unreachable on U+FEBF).
      {"cme2met =9\"\xEF\xBA\xBFosc", 11,
       "non-ASCII character U+FEBF outside a string or comment"},
      {"a = true'\xC5\xAE'\n", 9, outside},
      {"nm=0'\x7f['\xEF\xB3\xBF\n", 8, "non-ASCII character U+FCFF outside a string or comment"},
      // Stricter than TOML: a quoted part after a bare one in a dotted key.
      {"a.\"\xC5\xAE\" = 1\n", 3, outside},
  };
  for (const Case& c : refused) {
    INFO(c.text);
    const auto problem = toml_text_problem(c.text);
    REQUIRE(problem);
    CHECK(problem->offset == c.offset);
    CHECK(problem->what == c.what);
  }
  // Valid TOML with non-ASCII where toml++ reads it safely stays accepted.
  for (const std::string ok :
       {"title = \"\xC5\xAE \xE3\x80\x81\"\n", "# \xC5\xAE comment\nx = 1 # \xC5\xAE\n",
        "\"\xC5\xAE\" = 1\n", "a = '\xC5\xAE\\'\n", "a = \"\"\"\n\xC5\xAE \"\" \xC5\xAE\"\"\"\n",
        "a = '''\xC5\xAE''' # \xC5\xAE\n", "a = \"\"\"x\\\n  y\xC5\xAE\"\"\"\n",
        "\xEF\xBB\xBFx = 1\n", "\"a\".\"\xC5\xAE\" = 1\n", "a=\"\xC5\xAE\"\n",
        "a = [\"\xC5\xAE\",\"\xC5\xAE\"]\n",
        "a = {b=\"\xC5\xAE\"}\n", "[\"\xC5\xAE\"]\n"}) {
    INFO(ok);
    CHECK_FALSE(toml_text_problem(ok));
  }
}

TEST_CASE("toml guard: the loader reports the problem at its line and column") {
  try {
    load_spec_text("name = \"x\"\ntitle = \"ok \xC5\xAE\"\n  \xC5\xAEQ==2\n", "u.toml");
    FAIL("loaded");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "u.toml:3:3: error: non-ASCII character U+016E outside a string or comment\n"
          "      \xC5\xAEQ==2\n"
          "      ^");
  }
}

// ------------------------------------------------------------ macro names

TEST_CASE("every macro name on the list is refused, for every use") {
  const auto names = macro_names();
  CHECK(names.size() > 500);
  for (const char* expected : {"linux", "unix", "i386", "sparc", "mips", "sun", "WIN32", "NAN",
                               "INFINITY", "HUGE_VAL", "EOF", "errno", "stdin"})
    CHECK(std::find(names.begin(), names.end(), expected) != names.end());
  for (const auto name : names) {
    INFO(name);
    CHECK(is_macro_name(name));
    CHECK(is_reserved_word(name));
    for (const NameUse use : {NameUse::Symbol, NameUse::Input}) {
      const std::string problem = name_problem(name, use);
      const bool macro = problem.find("is a macro") != std::string::npos;
      CHECK(macro);
    }
  }
  CHECK(name_problem("linux") == "'linux' is a macro that C/C++ compilers predefine");
  CHECK(name_problem("NAN") == "'NAN' is a macro of the C/C++ headers the generated code includes");
  CHECK(name_problem("linux1") == "");
  CHECK(name_problem("Linux") == "");
}

namespace {

/// The names `command` prints as `#define NAME ...` (object-like only).
std::set<std::string> defined_names(const std::string& command) {
  std::set<std::string> names;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  REQUIRE(pipe);
  char line[4096];
  while (fgets(line, sizeof line, pipe)) {
    std::string s(line);
    if (s.rfind("#define ", 0) != 0) continue;
    const std::string name = s.substr(8, s.find_first_of(" (\n", 8) - 8);
    if (s.size() > 8 + name.size() && s[8 + name.size()] == '(') continue;  // function-like
    names.insert(name);
  }
  pclose(pipe);
  return names;
}

}  // namespace

TEST_CASE("the macros this build's compilers predefine are all refused, and are needed") {
  // If this fails after a compiler upgrade, rerun scripts/gen-macro-names.sh.
  int commands = 0;
  for (const std::string& command :
       {std::string(IDAPBC_C_COMPILER) + " -x c -dM -E /dev/null",
        std::string(IDAPBC_C_COMPILER) + " -x c -std=c99 -dM -E /dev/null",
        std::string(IDAPBC_CXX_COMPILER) + " -x c++ -std=gnu++17 -dM -E /dev/null",
        std::string(IDAPBC_CXX_COMPILER) + " -x c++ -std=c++17 -dM -E /dev/null",
        std::string(IDAPBC_C_COMPILER) + " -m32 -x c -dM -E /dev/null"}) {
    const std::set<std::string> names = defined_names(command);
    if (names.empty()) continue;  // -m32 unsupported here
    ++commands;
    for (const std::string& name : names) {
      if (name_problem(name).rfind("a name must match", 0) == 0) continue;  // _X, __x
      INFO(command << ": " << name);
      CHECK(is_macro_name(name));
    }
  }
  CHECK(commands >= 4);
  // And such a name really breaks a declaration (what the generated code does).
  const std::string compile = std::string(IDAPBC_C_COMPILER) +
                              " -x c -std=gnu11 -fsyntax-only - >/dev/null 2>&1";
  const auto compiles = [&](const std::string& source) {
    FILE* pipe = popen(compile.c_str(), "w");
    REQUIRE(pipe);
    fputs(source.c_str(), pipe);
    return pclose(pipe) == 0;
  };
  CHECK(compiles("double linux1;\n"));
  CHECK_FALSE(compiles("double linux;\n"));
  CHECK_FALSE(compiles("double unix;\n"));
}
