// Issue 12 end to end: inputs that crashed idapbc (stack overflow in GiNaC's
// parser, toml++'s unreachable code), kept it busy without end or made it
// allocate without bound, and names that broke the generated code, are each
// refused by `check` and `generate` with one `file:line:col: error:` message,
// exit code 2 and nothing written.
#include <catch2/catch.hpp>

#include "test_cli_run.hpp"

using namespace cli_test;

namespace {

const std::string kBad = std::string(IDAPBC_TEST_DATA) + "/bad/";

/// `check` and `generate` (both targets) refuse `spec` with exit 2, nothing
/// on stdout, nothing written; returns check's stderr.
std::string refused(const std::string& spec) {
  const Run check = run_idapbc({"check", spec});
  INFO(spec << "\n" << check.err);
  CHECK(check.exit_code == 2);
  CHECK(check.out.empty());
  for (const char* target : {"cpp", "c"}) {
    const ScratchDir out;
    const Run gen = run_idapbc({"generate", spec, "-o", (out / "g").string(), "--target", target});
    CHECK(gen.exit_code == 2);
    CHECK(gen.out.empty());
    CHECK(gen.err == check.err);
    CHECK(out.files().empty());
  }
  return check.err;
}

std::string headline(const std::string& err) { return lines_of(err).empty() ? "" : lines_of(err)[0]; }

}  // namespace

TEST_CASE("every file in tests/data/bad is refused with one error and exit 2", "[cli][hardening]") {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kBad)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    const std::string spec = entry.path().string();
    const std::string err = refused(spec);
    INFO(err);
    const std::vector<std::string> lines = lines_of(err);
    REQUIRE((lines.size() == 3 || lines.size() == 1));
    CHECK(starts_with(lines[0], spec + ":"));
    CHECK(lines[0].find(": error: ") != std::string::npos);
    for (const std::string& line : lines) CHECK(line.size() < 300);  // long lines are cut
  }
  CHECK(files >= 10);
}

TEST_CASE("the issue's inputs get these messages, at these places", "[cli][hardening]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"deep_parentheses.toml",
       ":28:106: error: parentheses and function calls nested deeper than 100 levels"},
      {"deep_sin.toml", ":28:409: error: parentheses and function calls nested deeper than 100 levels"},
      {"subnormal_gamma.toml",
       ":138:16: error: 'gamma' = 5e-324 is subnormal: give 0 or at least "
       "2.2250738585072014e-308 in magnitude"},
      {"huge_exponent.toml",
       ":28:9: error: the exponent of a power in V must be at most 100 in magnitude, got 1e+10"},
      {"expanded_power.toml",
       ":28:24: error: V would have about 39711 terms if expanded; the limit is 5000"},
      {"nested_exp.toml",
       ":28:6: error: V nests exponentials (exp, sinh, cosh, x^y) 3 deep; the limit is 2"},
      {"huge_constant.toml",
       ":28:20: error: a constant in V would have about 301030 digits; the limit is 10000"},
      {"fuzz_pole_in_domain.toml", ":11:12: error: singular expression: division by zero"},
      {"toml_unreachable.toml", ":1:1: error: non-ASCII character U+016E outside a string or comment"},
      {"predefined_macro_name.toml",
       ":19:8: error: invalid name 'linux' for a parameter: 'linux' is a macro that C/C++ "
       "compilers predefine"},
  };
  for (const auto& [file, message] : cases) {
    INFO(file);
    CHECK(headline(refused(kBad + file)) == kBad + file + message);
  }
  // The excerpt of a 20 KB line is the part around the caret.
  const std::vector<std::string> deep = lines_of(refused(kBad + "deep_parentheses.toml"));
  REQUIRE(deep.size() == 3);
  CHECK(deep[1] == "    ..." + std::string(160, '(') + "...");
  CHECK(deep[2] == "    " + std::string(83, ' ') + "^");
}

TEST_CASE("a spec over 1 MiB and an expression over 64 KiB are refused", "[cli][hardening]") {
  const std::string reference = read_file(reference_spec_path());
  const std::string from = "V = \"g*q1*sin(q2)\"";
  const auto with_V = [&](const std::string& V) {
    std::string text = reference;
    text.replace(text.find(from), from.size(), "V = \"" + V + "\"");
    return text;
  };
  std::string terms = "q1";
  while (terms.size() < 70000) terms += " + q1";
  const ScratchDir dir;
  SECTION("5 MB") {
    std::string huge = terms;
    while (huge.size() < 5000000) huge += huge;
    write_file(dir / "huge.toml", with_V(huge));
    const std::string spec = (dir / "huge.toml").string();
    CHECK_THAT(refused(spec), Catch::StartsWith(spec + ": error: the spec file has ") &&
                                  Catch::EndsWith(" bytes; a spec may have at most 1048576 (1 MiB)\n"));
  }
  SECTION("70 KB") {
    write_file(dir / "long.toml", with_V(terms));
    const std::string spec = (dir / "long.toml").string();
    CHECK(headline(refused(spec)) ==
          spec + ":62:6: error: V is 70002 bytes long; the limit is 65536 (64 KiB)");
  }
}

TEST_CASE("names a compiler predefines as macros are refused in every role", "[cli][hardening]") {
  // Each would have compiled to `double 1;` or similar in the generated code.
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"name = \"ball_and_beam\"", "name = \"linux\"",
       "invalid name 'linux' for the system: 'linux' is a macro that C/C++ compilers predefine"},
      {"name = \"q1\"", "name = \"unix\"",
       "invalid name 'unix' for a coordinate: 'unix' is a macro that C/C++ compilers predefine"},
      {"momenta = [\"p1\", \"p2\"]", "momenta = [\"i386\", \"p2\"]",
       "invalid name 'i386' for a momentum: 'i386' is a macro that C/C++ compilers predefine"},
      {"name = \"L\"", "name = \"sparc\"",
       "invalid name 'sparc' for a parameter: 'sparc' is a macro that C/C++ compilers predefine"},
      {"name = \"kv\"", "name = \"mips\"",
       "invalid name 'mips' for a gain: 'mips' is a macro that C/C++ compilers predefine"},
      {"name = \"u\"", "name = \"linux\"",
       "invalid name 'linux' for an input: 'linux' is a macro that C/C++ compilers predefine"},
      {"parameters = [\"beta1\",", "parameters = [\"unix\",",
       "invalid name 'unix' for an uncertain parameter: 'unix' is a macro that C/C++ compilers "
       "predefine"},
      {"name = \"g\"", "name = \"NAN\"",
       "invalid name 'NAN' for a parameter: 'NAN' is a macro of the C/C++ headers the generated "
       "code includes"},
  };
  const std::string reference = read_file(reference_spec_path());
  for (const Case& c : cases) {
    INFO(c.to);
    std::string text = reference;
    const auto at = text.find(c.from);
    REQUIRE(at != std::string::npos);
    text.replace(at, c.from.size(), c.to);
    const ScratchDir dir;
    write_file(dir / "spec.toml", text);
    const std::string spec = (dir / "spec.toml").string();
    const std::string line = headline(refused(spec));
    CHECK(starts_with(line, spec + ":"));
    CHECK(line.substr(line.find(": error: ") + 9) == c.message);
  }
}

TEST_CASE("a cube root around an M_d entry is decided, not simplified for minutes",
          "[cli][hardening]") {
  // Seed 1301 of scripts/mutate-check.sh: solve_J2 ran simplify_radicals on
  // J2 entries of any size and sat in GiNaC's normal(); the test's timeout
  // catches a return of that.
  const std::string spec = std::string(IDAPBC_TEST_DATA) + "/cube_root_md.toml";
  const Run check = run_idapbc({"check", spec});
  INFO(check.err);
  CHECK(check.exit_code == 1);
  CHECK_THAT(check.out, Catch::Contains(spec + ":121:"));
  CHECK_THAT(check.out, Catch::Contains("FAIL"));
}
