// The spec language for real designs: [definitions] (named subexpressions in
// file order, usable where what they use is), [[design_constants]] (the
// controller's constants, allowed in M_d, never in the plant) and sign()
// (in Phi only). Each error is one file:line:col diagnostic.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "spec/expression_parser.hpp"
#include "spec/spec_loader.hpp"

using namespace idapbc;

namespace {

const std::string kSpec = IDAPBC_TEST_DATA "/spec_language.toml";
const std::string kReference = IDAPBC_SOURCE_DIR "/systems/ball_and_beam.toml";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The test spec with its only occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = read(kSpec);
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  return text.replace(at, from.size(), to);
}

/// The first line of the error loading `text` reports.
std::string headline(const std::string& text) {
  try {
    load_spec_text(text, "t.toml");
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(0, what.find('\n'));
  }
  FAIL("the spec loaded without error");
  return {};
}

/// The 1-based line of the test spec holding `text`.
int line_of(const std::string& text) {
  std::istringstream in(read(kSpec));
  std::string line;
  for (int i = 1; std::getline(in, line); ++i)
    if (line.find(text) != std::string::npos) return i;
  FAIL("no line with " << text);
  return 0;
}

/// Whether a and b are the same expression (after substituting the second
/// spec's symbols by the first's, by name).
bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }

}  // namespace

TEST_CASE("definitions are written out: the fields equal the reference spec's", "[definitions]") {
  // The test spec without its design constant and sign() is the reference.
  std::string text = read(kSpec);
  const auto replace = [&](const std::string& from, const std::string& to) {
    for (std::size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
  };
  replace("a*", "");
  replace("/a + ", " + ");
  replace(" + sign(q1_dot)", "");
  replace(", a = 1.5", "");
  const Spec with = load_spec_text(text, "t.toml");
  const Spec reference = load_spec(kReference);
  // Same symbols by name: map the reference's onto the spec's.
  GiNaC::exmap rename;
  for (std::size_t i = 0; i < reference.n(); ++i) {
    rename[reference.coordinates[i].q] = with.coordinates[i].q;
    rename[reference.momenta[i]] = with.momenta[i];
  }
  for (std::size_t i = 0; i < reference.parameters.size(); ++i)
    rename[reference.parameters[i].symbol] = with.parameters[i].symbol;
  for (std::size_t i = 0; i < reference.gains.size(); ++i)
    rename[reference.gains[i].symbol] = with.gains[i].symbol;
  for (unsigned i = 0; i < 2; ++i)
    for (unsigned j = 0; j < 2; ++j) {
      CHECK(same(with.M.value(i, j), reference.M.value(i, j).subs(rename)));
      CHECK(same(with.M_d.value(i, j), reference.M_d.value(i, j).subs(rename)));
    }
  CHECK(same(with.V_d.value, reference.V_d.value.subs(rename)));
  // The names, in file order (toml++ sorts keys; the loader does not).
  REQUIRE(with.definitions.size() == 3);
  CHECK(with.definitions[0].name == "r2");
  CHECK(with.definitions[1].name == "r");
  CHECK(with.definitions[1].text == "sqrt(r2)");
  CHECK(with.definitions[2].name == "theta");
  CHECK(with.definitions[0].loc.line == line_of("r2 = \"L^2 + q1^2\""));
  CHECK(with.definitions[0].loc.column == 1);
}

TEST_CASE("a definition uses what is declared and the definitions above it", "[definitions]") {
  const int r2 = line_of("r2 = \"L^2 + q1^2\"");
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"", "r2 = \"L^2 + q1^2 + r\"")) ==
        "t.toml:" + std::to_string(r2) + ":20: error: 'r' is defined later in [definitions] (line " +
            std::to_string(r2 + 1) + "); a definition may only use those above it, so none can "
            "depend on itself");
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"", "r2 = \"L^2 + q1^2 + r2\"")) ==
        "t.toml:" + std::to_string(r2) + ":20: error: definition 'r2' uses itself");
  // Two that use each other: the first names the second as later.
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"\nr = \"sqrt(r2)\"", "r2 = \"r\"\nr = \"sqrt(r2)\"")) ==
        "t.toml:" + std::to_string(r2) + ":7: error: 'r' is defined later in [definitions] (line " +
            std::to_string(r2 + 1) + "); a definition may only use those above it, so none can "
            "depend on itself");
  CHECK(headline(edited("r = \"sqrt(r2)\"", "r = \"sqrt(r3)\"")) ==
        "t.toml:" + std::to_string(r2 + 1) + ":11: error: unknown symbol 'r3' in definition 'r'; "
                                             "did you mean 'r2'?");
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"", "L = \"q1^2\"")) ==
        "t.toml:" + std::to_string(r2) + ":1: error: name 'L' of a definition is already used by "
                                         "a parameter");
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"", "q1_dot = \"q1^2\"")) ==
        "t.toml:" + std::to_string(r2) + ":1: error: name 'q1_dot' of a definition is already "
                                         "used by the velocity of coordinate 'q1'");
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"", "sqrt = \"q1^2\"")) ==
        "t.toml:" + std::to_string(r2) + ":1: error: invalid name 'sqrt' for a definition: "
                                         "'sqrt' is a GiNaC function or constant");
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"", "prm = \"q1^2\"")) ==
        "t.toml:" + std::to_string(r2) + ":1: error: invalid name 'prm' for a definition: "
                                         "'prm' is reserved for the generated code");
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"", "r2 = [\"L^2\"]")) ==
        "t.toml:" + std::to_string(r2) + ":6: error: definition 'r2' must be a string (an "
                                         "expression) or a number");
  // A number is read exactly, as every number of a spec.
  const Spec spec = load_spec_text(edited("r2 = \"L^2 + q1^2\"", "c = 0.1\nr2 = \"L^2 + q1^2\""), "t.toml");
  CHECK(spec.definitions.front().value == GiNaC::numeric(1, 10));
}

TEST_CASE("a field may use a definition where it may use what the definition uses", "[definitions]") {
  const int m = line_of("[\"0\", \"r2\"]]");
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"", "r2 = \"L^2 + q1^2 + kp\"")) ==
        "t.toml:" + std::to_string(m) + ":13: error: M may depend on coordinates and parameters "
                                        "only; 'r2' is a definition that uses 'kp', a gain");
  // Through another definition: r uses r2, which uses q1_dot.
  CHECK(headline(edited("r2 = \"L^2 + q1^2\"", "r2 = \"L^2 + q1^2 + q1_dot\"")) ==
        "t.toml:" + std::to_string(m) + ":13: error: M may depend on coordinates and parameters "
                                        "only; 'r2' is a definition that uses 'q1_dot', a velocity");
  // A definition of velocities is fine in Phi, which may use them.
  CHECK_NOTHROW(load_spec_text(edited("Phi = [[\"q1_dot + sign(q1_dot)\",",
                                      "Phi = [[\"w + sign(q1_dot)\",")
                                   .replace(read(kSpec).find("r2 = "), 0, "w = \"q1_dot\"\n"),
                               "t.toml"));
}

TEST_CASE("the written-out size of a chain of definitions is limited", "[definitions][limits]") {
  std::string chain = "d0 = \"sin(q1)\"\n";
  for (int i = 1; i < 40; ++i)
    chain += "d" + std::to_string(i) + " = \"sin(d" + std::to_string(i - 1) + ")*cos(d" +
             std::to_string(i - 1) + ")\"\n";
  const std::string text = edited("r2 = \"L^2 + q1^2\"\n", "r2 = \"L^2 + q1^2\"\n" + chain);
  const std::string h = headline(text);
  CHECK_THAT(h, Catch::Contains(": error: definition 'd14' would have about 81917 nodes with its "
                                "definitions written out; the limit is 65536"));
}

TEST_CASE("design constants: in M_d, V_d, J2, Kv and q_star, never in the plant", "[design_constants]") {
  const Spec spec = load_spec(kSpec);
  REQUIRE(spec.design_constants.size() == 1);
  const Constant& a = spec.design_constants.front();
  CHECK(a.name == "a");
  CHECK(a.value == 2);
  CHECK(a.positive);
  CHECK(a.label == "scale of M_d");
  // prm order: parameters, gains, design constants.
  std::vector<std::string> prm;
  for (const Constant* c : spec.prm_constants()) prm.push_back(c->name);
  CHECK(prm == std::vector<std::string>{"L", "g", "kp", "kv", "a"});
  // A scenario may set it.
  CHECK(spec.scenarios.front().overrides.at("a") == 1.5);

  const std::string hint =
      " (design constants are the controller's: the plant's M, V, G and Phi may not use them)";
  CHECK(headline(edited("V = \"g*q1*sin(q2)\"", "V = \"a*g*q1*sin(q2)\"")) ==
        "t.toml:" + std::to_string(line_of("V = \"g*q1*sin(q2)\"")) +
            ":6: error: V may depend on coordinates and parameters only; 'a' is a design "
            "constant" + hint);
  CHECK(headline(edited("[\"0\",       \"q2_dot\"],", "[\"0\",       \"a*q2_dot\"],")) ==
        "t.toml:" + std::to_string(line_of("[\"0\",       \"q2_dot\"],")) +
            ":21: error: Phi may depend on coordinates, velocities, accelerations and parameters "
            "only; 'a' is a design constant" + hint);
  // Through a definition.
  CHECK_THAT(headline(edited("r2 = \"L^2 + q1^2\"", "r2 = \"a*L^2 + q1^2\"")),
             Catch::EndsWith("error: M may depend on coordinates and parameters only; 'r2' is a "
                             "definition that uses 'a', a design constant" + hint));
  CHECK_NOTHROW(load_spec_text(edited("Kv = [[\"kv\"]]", "Kv = [[\"a*kv\"]]"), "t.toml"));
  CHECK_NOTHROW(load_spec_text(edited("q_star = [\"0\", \"0\"]", "q_star = [\"0\", \"a - a\"]"), "t.toml"));
  // Declared positive: a value and every 'set' must be > 0.
  CHECK_THAT(headline(edited("a = 1.5 }", "a = -1 }")),
             Catch::EndsWith("error: 'a' is declared positive, but 'set' gives it -1"));
  // Its name is claimed like any other.
  CHECK_THAT(headline(edited("name = \"a\"\nlabel = \"scale of M_d\"", "name = \"kp\"\nlabel = \"x\"")),
             Catch::EndsWith("error: name 'kp' of a design constant is already used by a gain"));
}

TEST_CASE("sign() is -1, 0, 1 in Phi and refused where the checks differentiate", "[sign]") {
  const Spec spec = load_spec(kSpec);
  const GiNaC::ex q1_dot = spec.coordinates[0].q_dot;
  CHECK(same(spec.Phi.value(0, 0), q1_dot + GiNaC::csgn(q1_dot)));
  CHECK(GiNaC::csgn(GiNaC::numeric(-3)) == -1);
  CHECK(GiNaC::csgn(GiNaC::numeric(0)) == 0);

  const std::string vd = "V_d = \"g*(1 - cos(q2))/a";
  const std::string message =
      "sign() is not differentiable at 0, and V_d is differentiated (the matching PDEs, the "
      "equilibrium and the linearization): sign() may appear in Phi only";
  CHECK(headline(edited(vd, vd + " + sign(q1)")) ==
        "t.toml:" + std::to_string(line_of(vd)) + ":" + std::to_string(vd.size() + 4) +
            ": error: " + message);
  for (const auto& [from, to, field] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"V = \"g*q1*sin(q2)\"", "V = \"g*q1*sign(q2)\"", "V"},
           {"Kv = [[\"kv\"]]", "Kv = [[\"kv*(2 + sign(q1))\"]]", "Kv"},
           {"[\"a*r2\",        \"a*sqrt(2)*r^3\"]]", "[\"a*r2\", \"a*sqrt(2)*r^3 + sign(q1)^2\"]]", "M_d"}}) {
    INFO(field);
    CHECK_THAT(headline(edited(from, to)),
               Catch::EndsWith("error: sign() is not differentiable at 0, and " + field +
                               " is differentiated (the matching PDEs, the equilibrium and the "
                               "linearization): sign() may appear in Phi only"));
  }
  // Through a definition: said at the use.
  CHECK_THAT(headline(edited("r2 = \"L^2 + q1^2\"", "r2 = \"L^2 + q1^2*sign(q1)^2\"")),
             Catch::EndsWith("error: 'r2' calls sign(), which is not differentiable at 0, and M "
                             "is differentiated (the matching PDEs, the equilibrium and the "
                             "linearization): sign() may appear in Phi only"));
  CHECK_THAT(headline(edited("r2 = \"L^2 + q1^2\"", "sign = \"q1\"\nr2 = \"L^2 + q1^2\"")),
             Catch::Contains("invalid name 'sign' for a definition: 'sign' is a GiNaC function"));
}

TEST_CASE("a definition's name with a control character stays on one line", "[definitions]") {
  const std::string h = headline(edited("r2 = \"L^2 + q1^2\"", "\"a\\nb\" = \"q1\"\nr2 = \"L^2 + q1^2\""));
  CHECK_THAT(h, Catch::Contains("invalid name 'a\\nb' for a definition"));
}
