// `idapbc check` and `idapbc generate` end to end, through the real
// executable: every class of bad input of issue 2 gives exactly one
// `file:line:column: error:` message with the offending line and a caret,
// exit code 2 and no file written; a good design exits 0, a failing one 1;
// --json, --show and --latex carry what they promise.
#include <catch2/catch.hpp>
#include <ginac/ginac.h>

#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "test_cli_run.hpp"

using namespace cli_test;

namespace {

/// One deliberate mistake in the reference spec: `from` (which must occur
/// exactly once) becomes `to`. The error must point at the first `spot`
/// found from the start of the edit on, and say `message` (or start with it
/// when `prefix_only`).
struct Mistake {
  std::string what;
  std::string from, to;
  std::string spot;
  std::string message;
  bool prefix_only = false;
};

struct Expected {
  std::string text;      ///< the mutated spec
  int line = 0, column = 0;
};

Expected apply(const Mistake& m) {
  std::string text = read_file(reference_spec_path());
  const auto at = text.find(m.from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(m.from, at + 1) == std::string::npos);
  text.replace(at, m.from.size(), m.to);
  const auto spot = text.find(m.spot, at);
  REQUIRE(spot != std::string::npos);
  Expected e{text, 1, 1};
  for (std::size_t i = 0; i < spot; ++i) {
    if (text[i] == '\n') {
      ++e.line;
      e.column = 1;
    } else {
      ++e.column;
    }
  }
  return e;
}

/// The three lines of a diagnostic: headline, excerpt, caret.
void require_one_error(const std::string& err, const std::string& headline,
                       const std::string& source_line, int column, bool prefix_only) {
  INFO("stderr:\n" << err);
  const std::vector<std::string> lines = lines_of(err);
  REQUIRE(lines.size() == 3);
  if (prefix_only)
    REQUIRE(starts_with(lines[0], headline));
  else
    REQUIRE(lines[0] == headline);
  // A line over 160 bytes is shown as the 160 around the column (diagnostics.cpp);
  // every long line here has its column within the first 80.
  const bool cut = source_line.size() > 160 && column <= 80;
  REQUIRE(lines[1] == "    " + (cut ? source_line.substr(0, 160) + "..." : source_line));
  REQUIRE(lines[2] == "    " + std::string(static_cast<std::size_t>(column - 1), ' ') + "^");
}

/// `check` and both `generate` targets reject the spec the same way, and
/// write nothing.
void require_rejected(const fs::path& spec, const std::string& headline,
                      const std::string& source_line, int column, bool prefix_only) {
  const Run check = run_idapbc({"check", spec.string()});
  CHECK(check.exit_code == 2);
  CHECK(check.out.empty());
  require_one_error(check.err, headline, source_line, column, prefix_only);

  const Run json = run_idapbc({"check", "--json", spec.string()});
  CHECK(json.exit_code == 2);
  CHECK(json.out.empty());
  CHECK(json.err == check.err);

  for (const char* target : {"cpp", "c"}) {
    const ScratchDir out;
    const fs::path dir = out / "generated";
    const Run gen = run_idapbc({"generate", spec.string(), "-o", dir.string(), "--target", target});
    INFO("generate --target " << target);
    CHECK(gen.exit_code == 2);
    CHECK(gen.out.empty());
    CHECK(gen.err == check.err);
    CHECK_FALSE(fs::exists(dir));
    CHECK(out.files().empty());
  }
}

std::string line_at(const std::string& text, int line) { return lines_of(text).at(line - 1); }

std::string location(const fs::path& spec, const Expected& e) {
  return spec.string() + ":" + std::to_string(e.line) + ":" + std::to_string(e.column) +
         ": error: ";
}

const std::vector<Mistake> kMistakes = {
    {"unknown symbol, with a did-you-mean hint", R"~(V = "g*q1*sin(q2)")~",
     R"~(V = "g*q1*sin(qq2)")~", "qq2", "unknown symbol 'qq2' in V; did you mean 'q2'?"},
    {"misspelt function, with a did-you-mean hint", R"~(V = "g*q1*sin(q2)")~",
     R"~(V = "g*q1*sinn(q2)")~", "sinn", "unknown function 'sinn'; did you mean 'sin'?"},
    {"a symbol the field may not use", R"~(V = "g*q1*sin(q2)")~", R"~(V = "g*q1*sin(q2)*p1")~",
     "p1", "V may depend on coordinates and parameters only; 'p1' is a momentum"},
    {"parse error inside an expression: unmatched parenthesis",
     R"~(V_d = "g*(1 - cos(q2)) + kp)~", R"~(V_d = "g*(1 - cos(q2))) + kp)~", ") + kp",
     "unmatched ')'"},
    {"parse error inside an expression: missing operand", R"~(V = "g*q1*sin(q2)")~",
     R"~(V = "g*q1*sin(q2) +")~", "+\"", "expression ends after '+'"},
    {"parse error inside an expression: Python power", R"~(V = "g*q1*sin(q2)")~",
     R"~(V = "g*q1**2*sin(q2)")~", "**", "'**' is not an operator; write '^' for powers"},
    {"wrong matrix shape", "G = [[\"0\"],\n     [\"1\"]]",
     "G = [[\"0\", \"0\"],\n     [\"1\", \"0\"]]", "[[", "G must be 2 x 1 (n x m), got 2 x 2"},
    {"wrong matrix shape: ragged rows", "M = [[\"1\", \"0\"],", "M = [[\"1\", \"0\", \"0\"],",
     "[\"0\", \"L^2", "row 2 of M has 2 entries, but row 1 has 3"},
    {"M not symmetric", "M = [[\"1\", \"0\"],", "M = [[\"1\", \"q1\"],", "\"0\", \"L^2",
     "M must be symmetric: entry (1,2) is 'q1' but entry (2,1) is '0'"},
    {"M_d not symmetric", R"~(["L^2 + q1^2",)~", R"~(["L^2 + 2*q1^2",)~", "\"L^2 + 2*q1^2\"",
     "M_d must be symmetric: entry (1,2) is 'L^2 + q1^2' but entry (2,1) is 'L^2 + 2*q1^2'"},
    {"G rank-deficient", "G = [[\"0\"],\n     [\"1\"]]", "G = [[\"0\"],\n     [\"0\"]]", "[[",
     "G must have full column rank 1 (m), but its numeric rank is 0 at q1 = ", true},
    {"q_ddot squared in Phi", R"~("q2_ddot + q2_dot")~", R"~("q2_ddot^2 + q2_dot")~",
     "\"q2_ddot^2",
     "Phi must be affine in the accelerations: entry (4,2) 'q2_ddot^2 + q2_dot' has a nonzero "
     "second derivative in q2_ddot"},
    {"q_ddot inside a function in Phi", R"~("q2_ddot + q2_dot")~", R"~("sin(q2_ddot) + q2_dot")~",
     "\"sin(q2_ddot)",
     "Phi must be affine in the accelerations: entry (4,2) 'sin(q2_ddot) + q2_dot' has q2_ddot "
     "inside sin(...)"},
    {"wrong type: a string for the domain", "domain = [\"-pi\", \"pi\"]", "domain = \"wide\"",
     "\"wide\"", "'domain' must be an array of 2 numbers"},
    {"wrong type: a boolean for a value", "value = 9.81", "value = true", "true",
     "'value' must be a number or a string with a constant expression"},
    {"wrong type: a string for positive", "value = 9.81\npositive = true",
     "value = 9.81\npositive = \"yes\"", "\"yes\"", "'positive' must be true or false"},
    {"wrong type: a table for M", "M = [[\"1\", \"0\"],\n     [\"0\", \"L^2 + q1^2\"]]",
     "M = { a = 1 }", "{", "'M' must be an array of rows, each an array of strings or numbers"},
    {"a name taken twice", "name = \"L\"", "name = \"q1_dot\"", "\"q1_dot\"",
     "name 'q1_dot' of a parameter is already used by the velocity of coordinate 'q1'"},
    {"a reserved name", "name = \"g\"", "name = \"gamma\"", "\"gamma\"",
     "invalid name 'gamma' for a parameter: 'gamma' is reserved for the generated code"},
    {"an unknown key, with a did-you-mean hint", "J2 = \"solve\"", "J_2 = \"solve\"", "J_2",
     "unknown key 'J_2' in [design]; did you mean 'J2'?"},
    // It used to pass check; generate then failed with "File name too long"
    // and left an empty directory.
    {"a system name too long for a file name", "name = \"ball_and_beam\"",
     "name = \"" + std::string(300, 'b') + "\"", "\"bbb",
     "invalid name '" + std::string(300, 'b') +
         "' for the system: a name may have at most 64 characters, this one has 300"},
};

}  // namespace

TEST_CASE("each class of bad input gives one file:line:column error, exit 2, no output",
          "[cli][errors]") {
  for (const Mistake& m : kMistakes) {
    SECTION(m.what) {
      const Expected e = apply(m);
      const ScratchDir dir;
      const fs::path spec = dir / "spec.toml";
      write_file(spec, e.text);
      require_rejected(spec, location(spec, e) + m.message, line_at(e.text, e.line), e.column,
                       m.prefix_only);
    }
  }
}

TEST_CASE("a missing section or key is named, with the file", "[cli][errors]") {
  const std::string reference = read_file(reference_spec_path());
  const ScratchDir dir;
  const fs::path spec = dir / "spec.toml";
  SECTION("a missing section has no line to point at") {
    std::string text = reference;
    const auto begin = text.find("[model]"), end = text.find("[design]");
    REQUIRE(begin < end);
    text.erase(begin, end - begin);
    write_file(spec, text);
    const Run check = run_idapbc({"check", spec.string()});
    CHECK(check.exit_code == 2);
    CHECK(check.out.empty());
    CHECK(check.err == spec.string() + ": error: missing section [model]\n");
    const Run gen = run_idapbc({"generate", spec.string(), "-o", (dir / "out").string()});
    CHECK(gen.exit_code == 2);
    CHECK(gen.err == check.err);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  SECTION("a missing key points at its table") {
    const Mistake m{"", "V = \"g*q1*sin(q2)\"\n", "", "[design]", ""};
    Expected e = apply(m);
    // The error is at the [model] header, the last table header before the edit.
    const auto header = e.text.rfind("[model]", e.text.find("[design]"));
    e.line = 1 + static_cast<int>(std::count(e.text.begin(), e.text.begin() + header, '\n'));
    e.column = 1;
    write_file(spec, e.text);
    require_rejected(spec, location(spec, e) + "missing [model] key 'V'", "[model]", 1, false);
  }
}

TEST_CASE("a TOML syntax error is reported where toml++ found it", "[cli][errors]") {
  const std::string spec = std::string(IDAPBC_TEST_DATA) + "/bad/syntax_error.toml";
  const Run check = run_idapbc({"check", spec});
  CHECK(check.exit_code == 2);
  CHECK(check.out.empty());
  const std::vector<std::string> lines = lines_of(check.err);
  REQUIRE(lines.size() == 3);
  CHECK(starts_with(lines[0], spec + ":3:"));
  CHECK(lines[0].find(": error: invalid TOML: ") != std::string::npos);
  CHECK(lines[1] == "    domain = [-1 q1]");
}

TEST_CASE("a spec that cannot be opened", "[cli][errors]") {
  const ScratchDir dir;
  const std::string missing = (dir / "missing.toml").string();
  const Run check = run_idapbc({"check", missing});
  CHECK(check.exit_code == 2);
  CHECK(check.err == missing + ": error: cannot open the spec file: No such file or directory\n");
}

// ------------------------------------------------------------ exit codes

namespace {

/// The reference spec with `from` replaced by `to`, written to `dir`.
fs::path mutated_spec(const ScratchDir& dir, const std::string& from, const std::string& to) {
  const Expected e = apply({"", from, to, to, ""});
  const fs::path spec = dir / "spec.toml";
  write_file(spec, e.text);
  return spec;
}

/// The report line of the check titled `title` without the location a FAIL
/// line starts with, or "" when there is none.
std::string report_line(const std::string& report, const std::string& title) {
  for (std::string line : lines_of(report)) {
    if (const auto at = line.find(": FAIL  "); at != std::string::npos) line.erase(0, at + 2);
    if (line.size() > 6 && line.compare(6, title.size(), title) == 0) return line;
  }
  return {};
}

/// "spec:LINE:COL: " of the first occurrence of `key = ` in the file: where
/// its value starts.
std::string field_location(const fs::path& spec, const std::string& key) {
  const std::vector<std::string> lines = lines_of(read_file(spec));
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (starts_with(lines[i], key + " = "))
      return spec.string() + ":" + std::to_string(i + 1) + ":" + std::to_string(key.size() + 4) +
             ": ";
  FAIL("no line '" << key << " = ' in " << spec);
  return {};
}

/// The line of the report that starts with `prefix`, or "".
std::string line_starting(const std::string& report, const std::string& prefix) {
  for (const std::string& line : lines_of(report))
    if (starts_with(line, prefix)) return line;
  return {};
}

}  // namespace

TEST_CASE("check exits 0 on ball and beam", "[cli][check]") {
  const Run r = run_idapbc({"check", reference_spec_path()});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const std::vector<std::string> lines = lines_of(r.out);
  REQUIRE(lines.size() > 10);
  CHECK(lines.front() == "Ball and beam (" + reference_spec_path() + ")");
  CHECK(r.out.find("FAIL") == std::string::npos);
  CHECK(starts_with(report_line(r.out, "kinetic matching PDE"), "PASS"));
  CHECK(starts_with(report_line(r.out, "potential matching PDE"), "PASS"));
  CHECK(starts_with(report_line(r.out, "Hess V_d(q*) > 0"), "PASS"));
  CHECK(lines.back().find(" 0 failed") != std::string::npos);
}

TEST_CASE("check exits 1 on a failing design and says which check failed", "[cli][check]") {
  const ScratchDir dir;
  SECTION("M_d with m11 scaled by 1.1: the kinetic PDE fails, with a point") {
    const fs::path spec = mutated_spec(dir, R"~("sqrt(2)*sqrt(L^2 + q1^2)", "L^2)~",
                                       R"~("1.1*sqrt(2)*sqrt(L^2 + q1^2)", "L^2)~");
    const Run r = run_idapbc({"check", spec.string()});
    INFO(r.out << r.err);
    CHECK(r.exit_code == 1);
    CHECK(r.err.empty());
    CHECK(starts_with(report_line(r.out, "kinetic matching PDE"), "FAIL"));
    CHECK(r.out.find("not zero at q1 = ") != std::string::npos);
    CHECK(starts_with(report_line(r.out, "potential matching PDE"), "FAIL"));
    // generate refuses it as a failed check: exit 1, the report, nothing written.
    const Run gen = run_idapbc({"generate", spec.string(), "-o", (dir / "out").string()});
    CHECK(gen.exit_code == 1);
    CHECK(gen.out.empty());
    CHECK(starts_with(report_line(gen.err, "kinetic matching PDE"), "FAIL"));
    CHECK(lines_of(gen.err).back() ==
          spec.string() + ": error: the design does not verify; nothing was generated");
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  SECTION("V_d with the asinh term's sign flipped: the potential PDE fails") {
    const fs::path spec = mutated_spec(dir, "(q2 - asinh(q1/L)/sqrt(2))", "(q2 + asinh(q1/L)/sqrt(2))");
    const Run r = run_idapbc({"check", spec.string()});
    INFO(r.out << r.err);
    CHECK(r.exit_code == 1);
    CHECK(starts_with(report_line(r.out, "kinetic matching PDE"), "PASS"));
    CHECK(starts_with(report_line(r.out, "potential matching PDE"), "FAIL"));
  }
  SECTION("V_d = -g(1 - cos q2) + ...: the Hessian fails") {
    const fs::path spec = mutated_spec(dir, "V_d = \"g*(1 - cos(q2))", "V_d = \"-g*(1 - cos(q2))");
    const Run r = run_idapbc({"check", spec.string()});
    INFO(r.out << r.err);
    CHECK(r.exit_code == 1);
    // The potential PDE fails too (the g term of V_d matches the g term of V).
    CHECK(starts_with(report_line(r.out, "Hess V_d(q*) > 0"), "FAIL"));
    CHECK(r.out.find("q* is not a strict minimum of V_d") != std::string::npos);
  }
}

TEST_CASE("a FAIL line starts with file:line:col of the field to change", "[cli][check]") {
  const ScratchDir dir;
  SECTION("a wrong M_d: the kinetic PDE points at M_d, the potential PDE at V_d") {
    const fs::path spec = mutated_spec(dir, R"~("sqrt(2)*sqrt(L^2 + q1^2)", "L^2)~",
                                       R"~("1.1*sqrt(2)*sqrt(L^2 + q1^2)", "L^2)~");
    const Run r = run_idapbc({"check", spec.string()});
    INFO(r.out);
    CHECK(r.exit_code == 1);
    CHECK(starts_with(line_starting(r.out, field_location(spec, "M_d") + "FAIL  kinetic matching PDE"),
                      field_location(spec, "M_d") + "FAIL  kinetic matching PDE  residual != 0"));
    CHECK_FALSE(line_starting(r.out, field_location(spec, "V_d") + "FAIL  potential matching PDE").empty());
    // The other field the potential PDE depends on, as a compiler's note.
    CHECK(line_starting(r.out, field_location(spec, "M_d") + "note: potential matching PDE") ==
          field_location(spec, "M_d") + "note: potential matching PDE also depends on design.M_d");
    // PASS lines keep their column.
    CHECK(starts_with(line_starting(r.out, "PASS  M symmetric"), "PASS  M symmetric"));
  }
  SECTION("a wrong V_d: the Hessian points at V_d, with q_star as a note") {
    const fs::path spec = mutated_spec(dir, "V_d = \"g*(1 - cos(q2))", "V_d = \"-g*(1 - cos(q2))");
    const Run text = run_idapbc({"check", spec.string()});
    INFO(text.out);
    CHECK(text.exit_code == 1);
    CHECK_FALSE(line_starting(text.out, field_location(spec, "V_d") + "FAIL  Hess V_d(q*) > 0").empty());
    CHECK_FALSE(line_starting(text.out, field_location(spec, "q_star") +
                                            "note: Hess V_d(q*) > 0 also depends on design.q_star")
                    .empty());
    CHECK(text.out.find(field_location(spec, "M_d") + "FAIL") == std::string::npos);
    // --json has the same locations, the field to change first.
    const Run json = run_idapbc({"check", "--json", spec.string()});
    const nlohmann::json j = nlohmann::json::parse(json.out);
    bool seen = false;
    for (const auto& c : j.at("checks")) {
      if (c.at("id") != "equilibrium.hessian") continue;
      seen = true;
      const auto& where = c.at("locations");
      REQUIRE(where.size() == 2);
      CHECK(where[0].at("field") == "design.V_d");
      CHECK(where[0].at("file") == spec.string());
      CHECK(field_location(spec, "V_d") ==
            spec.string() + ":" + std::to_string(where[0].at("line").get<int>()) + ":" +
                std::to_string(where[0].at("column").get<int>()) + ": ");
      CHECK(where[1].at("field") == "design.q_star");
    }
    CHECK(seen);
  }
}

TEST_CASE("--json is valid JSON naming every check of the text report", "[cli][check][json]") {
  const Run text = run_idapbc({"check", reference_spec_path()});
  const Run json = run_idapbc({"check", "--json", reference_spec_path()});
  REQUIRE(json.exit_code == 0);
  REQUIRE(text.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(json.out);  // throws when not JSON
  CHECK(j.at("system") == "ball_and_beam");
  CHECK(j.at("passed") == true);
  const auto& checks = j.at("checks");
  REQUIRE(checks.is_array());
  std::set<std::string> ids;
  for (const auto& c : checks) {
    const std::string status = c.at("status"), title = c.at("title");
    INFO(title);
    CHECK(ids.insert(c.at("id").get<std::string>()).second);  // ids are unique
    CHECK(std::set<std::string>{"PASS", "INFO"}.count(status) == 1);
    CHECK(starts_with(report_line(text.out, title), status + "  " + title));
  }
  // As many checks as the text report counts.
  CHECK(starts_with(lines_of(text.out).back(), std::to_string(checks.size()) + " checks: "));
  for (const char* id : {"model.M", "model.G", "design.M_d", "design.J2", "pde.kinetic",
                         "pde.potential", "equilibrium.gradient", "equilibrium.hessian",
                         "stability.linearization", "adaptive.split", "adaptive.acceleration",
                         "adaptive.remainder.paper", "adaptive.remainder.matched"})
    CHECK(ids.count(id) == 1);

  // A failing design is still valid JSON, with passed = false and exit 1.
  const ScratchDir dir;
  const fs::path bad = mutated_spec(dir, "V_d = \"g*(1 - cos(q2))", "V_d = \"-g*(1 - cos(q2))");
  const Run failing = run_idapbc({"check", "--json", bad.string()});
  CHECK(failing.exit_code == 1);
  const nlohmann::json f = nlohmann::json::parse(failing.out);
  CHECK(f.at("passed") == false);
  bool hessian_failed = false;
  for (const auto& c : f.at("checks"))
    hessian_failed = hessian_failed || (c.at("id") == "equilibrium.hessian" && c.at("status") == "FAIL");
  CHECK(hessian_failed);
}

namespace {

const std::vector<std::string> kShown = {
    "J2[1,2]", "u_es", "u_di", "u_di_star", "beta_hat_dot[1]", "beta_hat_dot[2]",
    "beta_hat_dot[3]", "beta_hat_dot[4]", "dHd_star_dt + y_d^T Kv y_d"};

/// The text after "<name><separator>" on the line that starts so, with the
/// lines it continues on (indented by 4) joined by a space.
std::string shown(const std::string& out, const std::string& name, const std::string& separator) {
  const std::vector<std::string> lines = lines_of(out);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!starts_with(lines[i], name + separator)) continue;
    std::string text = lines[i].substr(name.size() + separator.size());
    while (i + 1 < lines.size() && starts_with(lines[i + 1], "    ")) text += " " + lines[++i].substr(4);
    return text;
  }
  FAIL("no line '" << name << separator << "...' in\n" << out);
  return {};
}

}  // namespace

TEST_CASE("--show prints J2, u_es, u_di, u_di*, the law and the remainder", "[cli][check][show]") {
  const Run r = run_idapbc({"check", "--show", reference_spec_path()});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  for (const std::string& name : kShown) CHECK_FALSE(shown(r.out, name, " = ").empty());

  // The printed J2 and u_di, read back, are the ball and beam's
  // (docs/mathematics.md §12; u_di = -kv G^T M_d^-1 p with G = (0, 1)^T).
  using namespace GiNaC;
  const possymbol L("L");
  const realsymbol q1("q1"), p1("p1"), p2("p2"), kv("kv");
  symtab table{{"L", L}, {"q1", q1}, {"p1", p1}, {"p2", p2}, {"kv", kv}};
  parser reader(table, true);
  const ex f = pow(L, 2) + pow(q1, 2);
  const ex j = q1 * p1 - sqrt(ex(2)) * q1 * p2 / sqrt(f);
  const matrix M_d{{sqrt(ex(2)) * sqrt(f), f}, {f, sqrt(ex(2)) * pow(f, numeric(3, 2))}};
  const matrix M_d_inv = M_d.inverse();
  const ex u_di = -kv * (M_d_inv(1, 0) * p1 + M_d_inv(1, 1) * p2);
  const ex printed_j = reader(shown(r.out, "J2[1,2]", " = "));
  const ex printed_u_di = reader(shown(r.out, "u_di", " = "));
  for (const auto& [a, b, c, d, e] : std::vector<std::tuple<double, double, double, double, double>>{
           {0.5, 0.3, -1.2, 0.7, 20}, {2.0, -1.7, 0.4, -0.9, 3}, {0.1, 4.0, 2.5, 1.5, 0.5}}) {
    const exmap at{{L, a}, {q1, b}, {p1, c}, {p2, d}, {kv, e}};
    const auto value = [&](const ex& x) { return ex_to<numeric>(x.subs(at).evalf()).to_double(); };
    INFO("L = " << a << ", q1 = " << b << ", p = (" << c << ", " << d << "), kv = " << e);
    CHECK(value(printed_j) == Approx(value(j)).epsilon(1e-12));
    CHECK(value(printed_u_di) == Approx(value(u_di)).epsilon(1e-12));
  }
}

TEST_CASE("--show wraps each quantity at 100 columns before a + or -, with no '+ -'",
          "[cli][check][show]") {
  for (const std::string system : {"cart_pole", "pvtol"}) {
    const Run r = run_idapbc({"check", "--show", std::string(IDAPBC_SOURCE_DIR) + "/systems/" +
                                                     system + ".toml"});
    INFO(system << "\n" << r.out);
    REQUIRE(r.exit_code == 0);
    std::size_t continued = 0;
    const std::string show = r.out.substr(r.out.find("\n\n") + 2);  // after the report
    for (const std::string& line : lines_of(show)) {
      CHECK(line.size() <= 100);
      CHECK(line.find("+ -") == std::string::npos);
      CHECK(line.find("- -") == std::string::npos);
      if (starts_with(line, "      ")) continue;  // the legend's second line
      if (starts_with(line, "    ")) {
        ++continued;
        CHECK((starts_with(line, "    + ") || starts_with(line, "    - ")));
      }
    }
    CHECK(continued > 0);  // both have quantities longer than a line
  }
  // PVTOL (n = 3) is derived with M_d^-1 as symbols: a legend says so.
  const Run pvtol = run_idapbc({"check", "--show", std::string(IDAPBC_SOURCE_DIR) + "/systems/pvtol.toml"});
  CHECK(lines_of(pvtol.out)[1] ==
        "where Mdinv_i_j is entry (i, j) of M_d^-1 (symbols of the structured derivation: the "
        "generated code");
  CHECK(pvtol.out.find("\n\nwhere Mdinv_i_j is entry (i, j) of M_d^-1") != std::string::npos);
}

TEST_CASE("--latex prints the same expressions in LaTeX", "[cli][check][show]") {
  const Run r = run_idapbc({"check", "--latex", reference_spec_path()});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  for (const std::string& name : kShown) {
    const std::string latex = shown(r.out, name, ": ");
    INFO(name << ": " << latex);
    REQUIRE(latex.size() > 2);
    CHECK(latex.front() == '$');
    CHECK(latex.back() == '$');
  }
  // sqrt(L^2 + q1^2) in J2, as LaTeX does it.
  CHECK(shown(r.out, "J2[1,2]", ": ").find("\\sqrt{") != std::string::npos);
}

TEST_CASE("definitions and design constants reach --show and the generated code", "[cli][definitions]") {
  const std::string spec = std::string(IDAPBC_TEST_DATA) + "/spec_language.toml";
  const Run show = run_idapbc({"check", "--show", spec});
  INFO(show.out << show.err);
  REQUIRE(show.exit_code == 0);
  CHECK(show.out.find("\nwhere r2 = L^2 + q1^2; r = sqrt(r2); theta = q2 - asinh(q1/L)/sqrt(2)\n") !=
        std::string::npos);
  CHECK(show.out.find("\nr = sqrt(r2)\n") != std::string::npos);
  CHECK(show.out.find("\nu_di = kv*(p1*r - sqrt(2)*p2)/(a*r^3)\n") != std::string::npos);

  const ScratchDir dir;
  const Run gen = run_idapbc({"generate", spec, "-o", (dir / "out").string()});
  INFO(gen.err);
  REQUIRE(gen.exit_code == 0);
  const std::string controller = read_file(dir / "out/ball_and_beam_defs_controller.hpp");
  CHECK(controller.find("// The spec's definitions, written out in the expressions below:\n"
                        "//   r2 = L^2 + q1^2\n//   r = sqrt(r2)\n") != std::string::npos);
  // The design constant is a member of Params, counted with the gains in prm.
  CHECK(controller.find("  double a = 2.0;  ///< scale of M_d\n") != std::string::npos);
  CHECK(controller.find("prm.a") != std::string::npos);
  CHECK(read_file(dir / "out/ball_and_beam_defs_system.cpp").find("\n    2, 3,\n") != std::string::npos);
  // sign(q1_dot) of Phi as the difference of two comparisons.
  CHECK(controller.find("((q_dot[0] > 0) - (q_dot[0] < 0))") != std::string::npos);
  for (const std::string& line : lines_of(controller)) CHECK(line.size() <= 100);
}
