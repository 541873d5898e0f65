// `idapbc check` on the shipped and synthetic systems, and on deliberate
// mistakes that must fail with the right check and a useful report.
#include <catch2/catch.hpp>

#include <fstream>
#include <type_traits>
#include <sstream>

#include "check/math_text.hpp"
#include "check/report_format.hpp"
#include "check/verification.hpp"
#include "spec/spec_loader.hpp"

using namespace idapbc;

namespace {

// verify() of a temporary spec does not compile: the model would point at it
// after it is freed (issue 10).
template <typename T, typename = void>
struct can_verify : std::false_type {};
template <typename T>
struct can_verify<T, std::void_t<decltype(verify(std::declval<T>()))>> : std::true_type {};
static_assert(!can_verify<Spec>::value, "verify(Spec&&) must stay deleted");
static_assert(can_verify<const Spec&>::value, "verify(const Spec&) must exist");
static_assert(can_verify<Spec&>::value, "verify(Spec&) must exist");

}  // namespace

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string ball_and_beam_path = std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml";

/// The ball-and-beam spec with one substring replaced (must occur).
Spec ball_and_beam_with(const std::string& from, const std::string& to) {
  std::string text = read(ball_and_beam_path);
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return load_spec_text(text, "mutated_ball_and_beam.toml");
}

const CheckResult& result(const CheckReport& r, const std::string& id) {
  for (const CheckResult& c : r.results)
    if (c.id == id) return c;
  FAIL("no check " << id << " in\n" << format_report_text(r));
  throw std::logic_error("unreachable");
}

bool mentions(const CheckResult& c, const std::string& what) {
  for (const std::string& d : c.details)
    if (d.find(what) != std::string::npos) return true;
  return c.figure.find(what) != std::string::npos;
}

}  // namespace

TEST_CASE("ball and beam passes every check", "[check]") {
  const Spec spec = load_spec(ball_and_beam_path);
  const Verification v = verify(spec);
  INFO(format_report_text(v.report));
  REQUIRE(v.report.passed());
  for (const char* id : {"model.M", "model.G", "design.M_d", "design.J2", "pde.kinetic",
                         "pde.potential", "equilibrium.gradient", "equilibrium.hessian",
                         "stability.linearization", "adaptive.remainder.paper"})
    CHECK(result(v.report, id).status == CheckStatus::Pass);
  // The unmatched uncertainty makes the paper's remainder nonzero.
  CHECK(result(v.report, "adaptive.remainder.paper").figure.find("not sign-definite") !=
        std::string::npos);
  CHECK(result(v.report, "adaptive.acceleration").figure.rfind("yes", 0) == 0);
}

TEST_CASE("ball and beam: the solved J2 is the paper's j", "[check][J2]") {
  const Spec spec = load_spec(ball_and_beam_path);
  const Verification v = verify(spec);
  REQUIRE(v.report.passed());
  GiNaC::symtab names;
  for (const Coordinate& c : spec.coordinates) names[c.name] = c.q;
  for (std::size_t i = 0; i < spec.momenta.size(); ++i) names[spec.momentum_names[i]] = spec.momenta[i];
  for (const Constant& c : spec.parameters) names[c.name] = c.symbol;
  GiNaC::parser reader(names);
  const GiNaC::ex expected = reader("q1*p1 - sqrt(2)*q1*p2/sqrt(L^2 + q1^2)");
  const ZeroTester tester(v.model.sample_boxes({true, false, false, false}));
  const ZeroVerdict same = tester.test(v.model.J2(0, 1) - expected);
  INFO("J2(1,2) = " << v.model.J2(0, 1));
  CHECK(same.is_zero);
  CHECK(tester.test(v.model.J2(0, 1) + v.model.J2(1, 0)).is_zero);
}

TEST_CASE("the paper's eq. 37 read without the q1 factor does not match (docs/paper-discrepancies.md)",
          "[check][J2][mistake]") {
  const std::string j = "q1*p1 - sqrt(2)*p2/sqrt(L^2 + q1^2)";
  const Spec spec = ball_and_beam_with("J2 = \"solve\"", "J2 = [[\"0\", \"" + j + "\"], [\"-(" + j + ")\", \"0\"]]");
  const Verification v = verify(spec);
  INFO(format_report_text(v.report));
  CHECK(result(v.report, "design.J2").status == CheckStatus::Pass);  // skew, as given
  const CheckResult& kinetic = result(v.report, "pde.kinetic");
  CHECK(kinetic.status == CheckStatus::Fail);
  CHECK(mentions(kinetic, "not zero at"));
}

TEST_CASE("M_d with m11 scaled by 1.1 fails the kinetic PDE with a counterexample",
          "[check][mistake]") {
  const Spec spec = ball_and_beam_with("[[\"sqrt(2)*sqrt(L^2 + q1^2)\"", "[[\"1.1*sqrt(2)*sqrt(L^2 + q1^2)\"");
  const Verification v = verify(spec);
  INFO(format_report_text(v.report));
  CHECK_FALSE(v.report.passed());
  const CheckResult& kinetic = result(v.report, "pde.kinetic");
  CHECK(kinetic.status == CheckStatus::Fail);
  CHECK(mentions(kinetic, "not zero at q1 = "));
  CHECK(result(v.report, "design.J2").status == CheckStatus::Fail);
  CHECK(result(v.report, "pde.potential").status == CheckStatus::Fail);
}

TEST_CASE("V_d with the asinh term's sign flipped fails the potential PDE", "[check][mistake]") {
  const Spec spec = ball_and_beam_with("q2 - asinh(q1/L)", "q2 + asinh(q1/L)");
  const Verification v = verify(spec);
  INFO(format_report_text(v.report));
  CHECK(result(v.report, "pde.kinetic").status == CheckStatus::Pass);
  const CheckResult& potential = result(v.report, "pde.potential");
  CHECK(potential.status == CheckStatus::Fail);
  CHECK(mentions(potential, "not zero at"));
  CHECK(mentions(potential, "simplified residual"));
}

TEST_CASE("V_d = -g(1 - cos q2) + ... fails the Hessian check", "[check][mistake]") {
  const Spec spec = ball_and_beam_with("g*(1 - cos(q2))", "-g*(1 - cos(q2))");
  const Verification v = verify(spec);
  INFO(format_report_text(v.report));
  const CheckResult& hessian = result(v.report, "equilibrium.hessian");
  CHECK(hessian.status == CheckStatus::Fail);
  CHECK(mentions(hessian, "not a strict minimum"));
  CHECK(result(v.report, "equilibrium.gradient").status == CheckStatus::Pass);
}

namespace {

/// The 1-based line of the first line of `spec` starting with `key = `.
int line_of_key(const Spec& spec, const std::string& key) {
  std::istringstream in(spec.text);
  std::string line;
  for (int i = 1; std::getline(in, line); ++i)
    if (line.rfind(key + " = ", 0) == 0) return i;
  FAIL("no key " << key);
  return 0;
}

}  // namespace

TEST_CASE("each check names the fields it concerns, where they are written", "[check][location]") {
  SECTION("kinetic PDE: M_d (a given J2 second); potential PDE: V_d, then M_d") {
    const Spec spec = ball_and_beam_with("[[\"sqrt(2)*sqrt(L^2 + q1^2)\"",
                                         "[[\"1.1*sqrt(2)*sqrt(L^2 + q1^2)\"");
    const Verification v = verify(spec);
    const CheckResult& kinetic = result(v.report, "pde.kinetic");
    REQUIRE(kinetic.locations.size() == 1);  // J2 is solved: M_d alone decides
    CHECK(kinetic.locations[0].field == "design.M_d");
    CHECK(kinetic.locations[0].loc.file == "mutated_ball_and_beam.toml");
    CHECK(kinetic.locations[0].loc.line == line_of_key(spec, "M_d"));
    CHECK(kinetic.locations[0].loc.column == 7);  // the value's '['
    const CheckResult& potential = result(v.report, "pde.potential");
    REQUIRE(potential.locations.size() == 2);
    CHECK(potential.locations[0].loc.line == line_of_key(spec, "V_d"));
    CHECK(potential.locations[1].field == "design.M_d");
    // The text report: the FAIL line starts as a compiler's error does.
    const std::string text = format_report_text(v.report);
    CHECK(text.find("\nmutated_ball_and_beam.toml:" + std::to_string(line_of_key(spec, "M_d")) +
                    ":7: FAIL  kinetic matching PDE") != std::string::npos);
  }
  SECTION("an explicit J2 is the kinetic PDE's second field") {
    const Spec spec = ball_and_beam_with(
        "J2 = \"solve\"", "J2 = [[\"0\", \"q1*p1\"], [\"-q1*p1\", \"0\"]]");
    const Verification v = verify(spec);
    const CheckResult& kinetic = result(v.report, "pde.kinetic");
    CHECK(kinetic.status == CheckStatus::Fail);
    REQUIRE(kinetic.locations.size() == 2);
    CHECK(kinetic.locations[0].field == "design.M_d");
    CHECK(kinetic.locations[1].field == "design.J2");
    CHECK(kinetic.locations[1].loc.line == line_of_key(spec, "J2"));
  }
  SECTION("Hess V_d: V_d, then q_star") {
    const Spec spec = ball_and_beam_with("g*(1 - cos(q2))", "-g*(1 - cos(q2))");
    const Verification v = verify(spec);
    const CheckResult& hessian = result(v.report, "equilibrium.hessian");
    REQUIRE(hessian.locations.size() == 2);
    CHECK(hessian.locations[0].field == "design.V_d");
    CHECK(hessian.locations[0].loc.line == line_of_key(spec, "V_d"));
    CHECK(hessian.locations[1].field == "design.q_star");
    CHECK(hessian.locations[1].loc.line == line_of_key(spec, "q_star"));
    const std::string text = format_report_text(v.report);
    CHECK(text.find("\nmutated_ball_and_beam.toml:" + std::to_string(line_of_key(spec, "q_star")) +
                    ":10: note: Hess V_d(q*) > 0 also depends on design.q_star\n") !=
          std::string::npos);
    // A PASS line has no location in front.
    CHECK(text.find("\nPASS  grad V_d(q*) = 0") != std::string::npos);
  }
}

TEST_CASE("synthetic n = 3, m = 2 system with G(q) passes", "[check]") {
  const Spec spec = load_spec(std::string(IDAPBC_TEST_DATA) + "/synthetic_3dof.toml");
  const Verification v = verify(spec);
  INFO(format_report_text(v.report));
  REQUIRE(v.report.passed());
  const CheckResult& j2 = result(v.report, "design.J2");
  CHECK(mentions(j2, "free unknown set to zero"));
  // G_perp G = 0 with G depending on q1.
  const GiNaC::matrix product = v.model.G_perp.mul(v.model.G);
  for (unsigned j = 0; j < product.cols(); ++j) CHECK(GiNaC::normal(product(0, j)).is_zero());
}

TEST_CASE("a fully actuated system passes with no PDEs", "[check]") {
  const Spec spec = load_spec(std::string(IDAPBC_TEST_DATA) + "/fully_actuated.toml");
  const Verification v = verify(spec);
  INFO(format_report_text(v.report));
  REQUIRE(v.report.passed());
  CHECK(result(v.report, "pde.kinetic").figure.find("fully actuated") != std::string::npos);
  CHECK(v.model.G_perp.rows() == 0);
}

TEST_CASE("the report is deterministic and the JSON names every check", "[check][report]") {
  const Spec spec = load_spec(ball_and_beam_path);
  const std::string a = format_report_text(verify(spec).report, false);
  const std::string b = format_report_text(verify(spec).report, false);
  CHECK(a == b);
  const std::string json = format_report_json(verify(spec).report);
  CHECK(json.find("\"pde.kinetic\"") != std::string::npos);
  CHECK(json.find("\"passed\": true") != std::string::npos);
}

TEST_CASE("a pole of the controller inside the domain fails the check with its location") {
  // V_d + 1/cos(q1) - 1 keeps the minimum at 0, but u_es then divides by
  // cos(q1)^2, which vanishes at q1 = pi/2 inside [-pi, pi].
  std::string text = read(std::string(IDAPBC_TEST_DATA) + "/fully_actuated.toml");
  const std::string vd = "V_d = \"kp/2*(q1^2 + q2^2)\"";
  const auto at = text.find(vd);
  REQUIRE(at != std::string::npos);
  text.replace(at, vd.size(), "V_d = \"kp/2*(q1^2 + q2^2) + 1/cos(q1) - 1\"");
  const Spec wide_spec = load_spec_text(text, "pole.toml");  // outlives the model's pointer to it
  const Verification wide = verify(wide_spec);
  const CheckResult& pole = result(wide.report, "design.poles");
  CHECK(pole.status == CheckStatus::Fail);
  CHECK_THAT(pole.figure, Catch::Contains("cos(q1) = 0"));
  REQUIRE(pole.details.size() == 1);
  CHECK_THAT(pole.details[0], Catch::Contains("q1 = 1.5708") || Catch::Contains("q1 = -1.5708"));
  CHECK_FALSE(wide.report.passed());

  // The same design on |q1| < 1.5 has no pole.
  const std::string domain = "domain = [\"-pi\", \"pi\"]";
  text.replace(text.find(domain), domain.size(), "domain = [-1.5, 1.5]");
  const Spec narrow_spec = load_spec_text(text, "no_pole.toml");
  const Verification narrow = verify(narrow_spec);
  INFO(format_report_text(narrow.report));
  CHECK(result(narrow.report, "design.poles").status == CheckStatus::Pass);
  CHECK(narrow.report.passed());
}

TEST_CASE("a singular M_d is a FAIL line of the report, not an exception", "[check][regression]") {
  // Issue 14: M_d = 0 printed GiNaC's "matrix::inverse(): singular matrix" with exit 2.
  const Spec spec = ball_and_beam_with(
      "M_d = [[\"sqrt(2)*sqrt(L^2 + q1^2)\", \"L^2 + q1^2\"],\n"
      "       [\"L^2 + q1^2\",               \"sqrt(2)*(L^2 + q1^2)^(3/2)\"]]",
      "M_d = [[\"0\", \"0\"], [\"0\", \"0\"]]");
  for (Derivation d : {Derivation::Symbolic, Derivation::Structured}) {
    CheckOptions options;
    options.derivation = d;
    const Verification v = verify(spec, options);
    CHECK_FALSE(v.report.passed());
    const CheckResult& md = result(v.report, "design.M_d");
    CHECK(md.status == CheckStatus::Fail);
    if (d == Derivation::Symbolic) CHECK_THAT(md.figure, Catch::Contains("M_d is singular"));
  }
}

TEST_CASE("a design with definitions, a design constant and sign() in Phi passes", "[check][definitions]") {
  const Spec spec = load_spec(std::string(IDAPBC_TEST_DATA) + "/spec_language.toml");
  const Verification v = verify(spec);
  INFO(format_report_text(v.report));
  REQUIRE(v.report.passed());
  // The report says what the names stand for, and writes the figures with them.
  const std::string text = format_report_text(v.report);
  CHECK(text.find("\nwhere r2 = L^2 + q1^2; r = sqrt(r2); theta = q2 - asinh(q1/L)/sqrt(2)\n") !=
        std::string::npos);
  CHECK(result(v.report, "design.J2").figure == "J2(1,2) = a*(p1*r - sqrt(2)*p2)*q1/r");
  // --show: the definitions first, then every quantity folded.
  REQUIRE(v.report.shown.size() > 3);
  CHECK(v.report.shown[0].name == "r2");
  CHECK(v.report.shown[1].name == "r");
  CHECK(math_text(v.report.shown[1].value) == "sqrt(r2)");
  const std::string shown = format_shown(v.report, false);
  CHECK(shown.find("u_di = kv*(p1*r - sqrt(2)*p2)/(a*r^3)\n") != std::string::npos);
  // Folding is for display: the model itself has no definition's symbol.
  for (const Definition& d : spec.definitions) CHECK_FALSE(v.model.V_d.has(d.symbol));
  // sign(q1_dot) of Phi reaches the adaptive law.
  CHECK(shown.find("sign(q1_dot)") != std::string::npos);
}
