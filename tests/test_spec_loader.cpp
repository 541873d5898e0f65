// The spec loader: the reference spec loads with the right content, and every
// bad input is reported at the offending TOML value with the message a user
// can act on (file:line:col: error: ..., the line, a caret under the spot).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "spec/exact_number.hpp"
#include "spec/expression_parser.hpp"
#include "spec/free_text.hpp"
#include "spec/identifiers.hpp"
#include "spec/spec_loader.hpp"
#include "spec/suggestion.hpp"

using namespace idapbc;

namespace {

// A small valid spec; each bad-input test changes one piece of it. The line
// numbers in the expected messages refer to this text.
const std::string kBase = R"~(name = "demo"
momenta = ["p1", "p2"]

[[coordinates]]
name = "q1"
domain = [-2, 2]

[[coordinates]]
name = "q2"
domain = ["-pi/2", "pi/2"]

[[parameters]]
name = "L"
value = 0.5
positive = true

[[gains]]
name = "kv"
value = 2

[[inputs]]
name = "u"

[model]
M = [["1", "0"], ["0", "L^2 + q1^2"]]
V = "q1*sin(q2)"
G = [["0"], ["1"]]

[design]
M_d = [["1", "0"], ["0", "1"]]
V_d = "q1^2 + q2^2"
J2 = "solve"
Kv = [["kv"]]
q_star = ["0", "0"]

[uncertainty]
parameters = ["b1"]
Phi = [["q1_dot", "q2_ddot"]]
gamma = [0.5]

[[scenarios]]
name = "s1"
q0 = [0, "pi/4"]
p0 = [0, 1]
set = { kv = 3, L = 2 }
)~";

/// `text` with its only occurrence of `from` replaced by `to`.
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  return text.replace(at, from.size(), to);
}

/// What a failed load reported: the first line of the message, the quoted
/// source line and the text starting at the caret.
struct Failure {
  std::string headline;
  std::string source_line;
  std::string at_caret;
};

Failure failure_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    std::istringstream lines(e.what());
    Failure f;
    std::string caret_line;
    std::getline(lines, f.headline);
    std::getline(lines, f.source_line);
    std::getline(lines, caret_line);
    const auto caret = caret_line.find('^');
    if (caret != std::string::npos && caret < f.source_line.size())
      f.at_caret = f.source_line.substr(caret);
    if (f.source_line.size() >= 4) f.source_line.erase(0, 4);  // the excerpt's indent
    if (!f.at_caret.empty()) CHECK(caret_line.size() == caret + 1);
    return f;
  }
  FAIL("the spec loaded without error");
  return {};
}

Failure failure_of(const std::string& text) {
  return failure_of([&] { load_spec_text(text, "t.toml"); });
}

/// Starts with: the caret points at the start of `prefix`.
bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

const std::string kReference = IDAPBC_SOURCE_DIR "/systems/ball_and_beam.toml";
const std::string kBad = IDAPBC_TEST_DATA "/bad/";

}  // namespace

// ------------------------------------------------------------ valid specs

TEST_CASE("the reference spec loads with the right sizes and values") {
  const Spec s = load_spec(kReference);
  CHECK(s.name == "ball_and_beam");
  CHECK(s.title == "Ball and beam");
  REQUIRE(s.n() == 2);
  REQUIRE(s.m() == 1);
  REQUIRE(s.k() == 4);
  REQUIRE(s.scenarios.size() == 3);

  CHECK(s.coordinates[0].name == "q1");
  CHECK(s.coordinates[0].label == "ball position");
  CHECK(s.coordinates[1].unit == "rad");
  CHECK(s.coordinates[0].lo == -200);
  CHECK(s.coordinates[1].hi == Approx(M_PI));
  CHECK(s.coordinates[1].q_ddot.get_name() == "q2_ddot");
  CHECK(s.momentum_names == std::vector<std::string>{"p1", "p2"});
  CHECK(s.p_lo == -2);
  CHECK(s.p_hi == 2);

  REQUIRE(s.parameters.size() == 2);
  const Constant& L = s.parameters[0];
  CHECK(L.name == "L");
  CHECK(L.value == 0.5);
  CHECK(L.positive);
  CHECK(L.symbol.info(GiNaC::info_flags::positive));
  REQUIRE(s.gains.size() == 2);
  CHECK(s.gains[1].name == "kv");
  CHECK(s.gains[1].value == 20);
  CHECK(s.gains[1].positive);  // gains are positive by default
  CHECK(s.gains[1].unit.empty());
  CHECK(s.inputs[0].name == "u");
  CHECK(s.uncertain[3].name == "beta4");
  CHECK(s.uncertain[3].label == "beam inertia error");
  CHECK(s.uncertain[3].beta_hat.get_name() == "beta4_hat");

  const GiNaC::ex q1 = s.coordinates[0].q, q2 = s.coordinates[1].q;
  const GiNaC::ex Lsym = L.symbol;
  CHECK((s.M.value(1, 1) - (GiNaC::pow(Lsym, 2) + GiNaC::pow(q1, 2))).expand().is_zero());
  CHECK(s.M.key == "model.M");
  CHECK(s.M_d.value.rows() == 2);
  CHECK((s.M_d.value(1, 1) - GiNaC::sqrt(GiNaC::ex(2)) * GiNaC::pow(Lsym * Lsym + q1 * q1, GiNaC::numeric(3, 2)))
            .expand()
            .is_zero());
  CHECK((s.V.value - s.parameters[1].symbol * q1 * GiNaC::sin(q2)).expand().is_zero());
  CHECK(s.V.text == "g*q1*sin(q2)");
  CHECK(s.G.value.cols() == 1);
  CHECK(s.solve_J2);
  CHECK(s.Kv.value(0, 0) == s.gains[1].symbol);
  CHECK(s.q_star == std::vector<GiNaC::ex>{0, 0});
  CHECK(s.Phi.value.rows() == 4);
  CHECK((s.Phi.value(3, 1) - s.coordinates[1].q_ddot - s.coordinates[1].q_dot).is_zero());
  CHECK(s.gamma == std::vector<double>{0.001, 0.1, 0.5, 0.01});
  CHECK(s.law == AdaptiveLaw::Paper);

  const Scenario& case1 = s.scenarios[0];
  CHECK(case1.name == "case1");
  CHECK(case1.t_end == 100);
  CHECK(case1.q0[0] == 0);
  CHECK(case1.q0[1] == Approx(91.7 * M_PI / 180).epsilon(1e-15));
  CHECK(case1.q_dot0 == std::vector<double>{0, 0});
  CHECK(case1.beta_true == std::vector<double>{0.2, 0.4, 0.3, 0.05});
  CHECK(case1.overrides == std::map<std::string, double>{{"kp", 1}, {"kv", 20}, {"L", 0.5}});
  CHECK(case1.claims.size() == 2);
  CHECK(s.scenarios[1].gamma == std::vector<double>{0.001, 0.5, 1, 0.01});
  CHECK(s.scenarios[2].q0 == std::vector<double>{10, 0});
  CHECK(s.scenarios[2].beta_hat0 == std::vector<double>{0.1, 0.2, 0.05, 0.25});
  CHECK(s.scenarios[2].overrides.at("L") == 10);
}

TEST_CASE("defaults fill what the spec leaves out") {
  const Spec s = load_spec_text(edit(kBase, "positive = true\n", ""), "t.toml");
  CHECK(!s.parameters[0].positive);  // parameters are not positive unless declared
  CHECK(!s.parameters[0].symbol.info(GiNaC::info_flags::positive));
  CHECK(s.title == "demo");
  CHECK(s.description.empty());
  CHECK(s.coordinates[0].label == "q1");
  CHECK(s.coordinates[0].unit.empty());
  CHECK(s.gains[0].positive);
  CHECK(s.inputs[0].label == "u");
  CHECK(s.uncertain[0].label == "b1");
  CHECK(s.law == AdaptiveLaw::Paper);
  CHECK(s.p_lo == -1);
  CHECK(s.p_hi == 1);
  const Scenario& sc = s.scenarios[0];
  CHECK(sc.title == "s1");
  CHECK(sc.t_end == 10);
  CHECK(sc.gamma == std::vector<double>{0.5});  // from [uncertainty]
  CHECK(sc.beta_hat0 == std::vector<double>{0});
  CHECK(sc.beta_true == std::vector<double>{0});
  CHECK(sc.claims.empty());
}

TEST_CASE("p0 is turned into q_dot0 with the scenario's parameter values") {
  // M(q0) = diag(1, L^2 + 0) with set L = 2: q_dot0 = (0, 1/4).
  const Spec s = load_spec_text(kBase, "t.toml");
  CHECK(s.scenarios[0].q_dot0 == std::vector<double>{0, 0.25});
  const Spec direct = load_spec_text(edit(kBase, "p0 = [0, 1]", "q_dot0 = [1, \"2*pi\"]"), "t.toml");
  CHECK(direct.scenarios[0].q_dot0 == std::vector<double>{1, 2 * M_PI});
}

TEST_CASE("without [uncertainty] or scenarios there is nothing uncertain") {
  std::string text = kBase.substr(0, kBase.find("[uncertainty]"));
  const Spec s = load_spec_text(text, "t.toml");
  CHECK(s.k() == 0);
  CHECK(s.Phi.value.rows() == 0);
  CHECK(s.Phi.value.cols() == 2);
  CHECK(s.scenarios.empty());
}

TEST_CASE("numbers are exact and an explicit skew J2 is kept") {
  const Spec s = load_spec_text(
      edit(edit(kBase, R"~(J2 = "solve")~", R"~(J2 = [["0", "q1*p2"], ["-q1*p2", 0]])~"),
           R"~(M_d = [["1", "0"], ["0", "1"]])~", R"~(M_d = [[0.1, "2.5e-1*q1"], ["q1/4", 1]])~"),
      "t.toml");
  CHECK(!s.solve_J2);
  CHECK(s.J2.value(1, 0) == -s.coordinates[0].q * s.momenta[1]);
  CHECK(s.M_d.value(0, 0) == GiNaC::numeric(1, 10));
  CHECK(s.M_d.value(0, 1) == s.coordinates[0].q / 4);
}

TEST_CASE("symmetry falls back to numbers when expand cannot decide") {
  // sin^2 and 1 - cos^2 do not expand to the same thing; they agree numerically.
  const Spec s = load_spec_text(
      edit(kBase, R"~(M_d = [["1", "0"], ["0", "1"]])~",
           R"~(M_d = [["2", "sin(q1)^2"], ["1 - cos(q1)^2", "2"]])~"),
      "t.toml");
  CHECK(s.M_d.value(0, 1) != s.M_d.value(1, 0));
}

// ------------------------------------------------------------ bad inputs

TEST_CASE("a file that cannot be opened") {
  const Failure f = failure_of([] { load_spec(kBad + "no_such_file.toml"); });
  CHECK(f.headline ==
        kBad + "no_such_file.toml: error: cannot open the spec file: No such file or directory");
}

TEST_CASE("a spec must be a regular file of at most 1 MiB") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("idapbc_spec_files_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto headline = [](const std::string& path) {
    return failure_of([&] { load_spec(path); }).headline;
  };
  // Each used to be read as a spec: a directory as an empty one ("missing
  // top-level key 'name'"), a FIFO blocked for ever, /dev/zero grew without end.
  CHECK(headline(dir.string()) ==
        dir.string() + ": error: the spec must be a regular file, this is a directory");
  const fs::path fifo = dir / "fifo.toml";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(headline(fifo.string()) ==
        fifo.string() + ": error: the spec must be a regular file, this is a FIFO");
  CHECK(headline("/dev/zero") ==
        "/dev/zero: error: the spec must be a regular file, this is a character device");

  const fs::path big = dir / "big.toml";
  std::ofstream(big) << kBase << std::string(kMaxSpecBytes - kBase.size() + 1, '#');
  CHECK(headline(big.string()) == big.string() + ": error: the spec file has 1048577 bytes; a spec "
                                                 "may have at most 1048576 (1 MiB)");
  // Exactly at the limit still loads (a trailing comment).
  fs::resize_file(big, kMaxSpecBytes);
  CHECK(load_spec(big.string()).name == "demo");

  const fs::path unreadable = dir / "unreadable.toml";
  std::ofstream(unreadable) << kBase;
  fs::permissions(unreadable, fs::perms::none);
  if (::geteuid() != 0)  // root reads anything
    CHECK(headline(unreadable.string()) ==
          unreadable.string() + ": error: cannot open the spec file: Permission denied");
  fs::remove_all(dir);
}

TEST_CASE("a TOML syntax error is reported at its source region") {
  const Failure f = failure_of([] { load_spec(kBad + "syntax_error.toml"); });
  CHECK(f.headline == kBad +
                          "syntax_error.toml:3:14: error: invalid TOML: error while parsing "
                          "array: expected comma or closing ']', saw 'q'");
  CHECK(f.source_line == "domain = [-1 q1]");
  CHECK(starts_with(f.at_caret, "q1]"));
}

TEST_CASE("an unknown symbol gets a did-you-mean hint") {
  const Failure f = failure_of(edit(kBase, R"~(V = "q1*sin(q2)")~", R"~(V = "q1*sin(q3)")~"));
  CHECK(f.headline == "t.toml:26:13: error: unknown symbol 'q3' in V; did you mean 'q1'?");
  CHECK(f.source_line == R"~(V = "q1*sin(q3)")~");
  CHECK(starts_with(f.at_caret, "q3)"));
}

TEST_CASE("a misspelt function gets a did-you-mean hint") {
  const Failure f = failure_of(edit(kBase, R"~(V = "q1*sin(q2)")~", R"~(V = "q1*sni(q2)")~"));
  CHECK(f.headline == "t.toml:26:9: error: unknown function 'sni'; did you mean 'sin'?");
  CHECK(starts_with(f.at_caret, "sni("));
}

TEST_CASE("a symbol the field may not use says what it is") {
  SECTION("a momentum in M") {
    const Failure f = failure_of(edit(kBase, R"~("L^2 + q1^2")~", R"~("L^2 + p1")~"));
    CHECK(f.headline ==
          "t.toml:25:31: error: M may depend on coordinates and parameters only; 'p1' is a momentum");
    CHECK(starts_with(f.at_caret, "p1\""));
  }
  SECTION("a velocity in V_d") {
    const Failure f = failure_of(edit(kBase, R"~("q1^2 + q2^2")~", R"~("q1^2 + q2_dot^2")~"));
    CHECK(f.headline ==
          "t.toml:31:15: error: V_d may depend on coordinates, parameters, gains and design constants only; "
          "'q2_dot' is a velocity");
  }
  SECTION("a coordinate in q_star") {
    const Failure f = failure_of(edit(kBase, R"~(q_star = ["0", "0"])~", R"~(q_star = ["0", "2*q1"])~"));
    CHECK(f.headline ==
          "t.toml:34:19: error: q_star may depend on parameters and design constants only; 'q1' is a coordinate");
  }
  SECTION("a gain in Phi") {
    const Failure f = failure_of(edit(kBase, R"~("q1_dot", "q2_ddot")~", R"~("kv*q1_dot", "q2_ddot")~"));
    CHECK(f.headline ==
          "t.toml:38:10: error: Phi may depend on coordinates, velocities, accelerations and "
          "parameters only; 'kv' is a gain");
  }
  SECTION("an input in V") {
    const Failure f = failure_of(edit(kBase, R"~(V = "q1*sin(q2)")~", R"~(V = "u*sin(q2)")~"));
    CHECK(f.headline == "t.toml:26:6: error: V may depend on coordinates and parameters only; "
                        "'u' is an input");
  }
  SECTION("a parameter in a scenario value") {
    const Failure f = failure_of(edit(kBase, R"~(q0 = [0, "pi/4"])~", R"~(q0 = [0, "pi/4 + L"])~"));
    CHECK(f.headline == "t.toml:43:18: error: q0 must be a constant expression; 'L' is a parameter");
    CHECK(starts_with(f.at_caret, "L\"]"));
  }
}

TEST_CASE("parse errors point inside the expression") {
  const auto headline = [](const std::string& V) {
    return failure_of(edit(kBase, R"~(V = "q1*sin(q2)")~", "V = \"" + V + "\"")).headline;
  };
  CHECK(headline("(q1 + 1") == "t.toml:26:6: error: unclosed '('");
  CHECK(headline("q1 + 1)") == "t.toml:26:12: error: unmatched ')'");
  CHECK(headline("q1 $ 2") == "t.toml:26:9: error: unexpected character '$'");
  CHECK(headline("q1 +") == "t.toml:26:9: error: expression ends after '+'");
  CHECK(headline("") == "t.toml:26:6: error: empty expression");
  CHECK(headline("q1 q2") == "t.toml:26:9: error: missing operator before 'q2'");
  CHECK(headline("2q1") == "t.toml:26:7: error: missing operator before 'q1'");
  CHECK(headline("*q1") == "t.toml:26:6: error: expected an operand before '*'");
  CHECK(headline("sin(q1, q2)") == "t.toml:26:16: error: sin takes 1 argument, got 2");
  CHECK(headline("pow(q1)") == "t.toml:26:12: error: pow takes 2 arguments, got 1");
  CHECK(headline("sin()") == "t.toml:26:10: error: sin takes 1 argument, got 0");
  CHECK(headline("q1, q2") == "t.toml:26:8: error: ',' outside the argument list of a function");
  CHECK(headline("sin") == "t.toml:26:6: error: 'sin' is a function; write sin(...)");
  CHECK(headline("q1(2)") == "t.toml:26:6: error: 'q1' is not a function");
  CHECK(headline("q1**2") == "t.toml:26:8: error: '**' is not an operator; write '^' for powers");
  CHECK(headline("q1^2^3") == "t.toml:26:10: error: 'a^b^c' is ambiguous; add parentheses");
  CHECK(headline("1/0") == "t.toml:26:6: error: singular expression: division by zero");
  CHECK(headline("log(0)") == "t.toml:26:6: error: singular expression: log(0)");
  CHECK(headline("Pi*q1") == "t.toml:26:6: error: unknown symbol 'Pi' in V; did you mean 'pi'?");
}

TEST_CASE("a sign after an operator must be parenthesized") {
  // GiNaC's parser reads 2*-q1+q2 as 2*(-q1+q2): refuse rather than misread.
  const Failure f = failure_of(edit(kBase, R"~(V = "q1*sin(q2)")~", R"~(V = "2*-q1 + q2")~"));
  CHECK(f.headline == "t.toml:26:8: error: a sign right after '*' needs parentheses: write '*(-...)'");
  CHECK(starts_with(f.at_caret, "-q1"));
  // where GiNaC reads it right, a sign is fine
  CHECK_NOTHROW(load_spec_text(edit(kBase, R"~(V = "q1*sin(q2)")~", R"~(V = "-q1 + 2*(-q2) + sin(-q1)")~"),
                               "t.toml"));
}

TEST_CASE("an expression that is neither string nor number") {
  const Failure f = failure_of(edit(kBase, R"~(V = "q1*sin(q2)")~", "V = true"));
  CHECK(f.headline == "t.toml:26:5: error: 'V' must be a string or a number");
  const Failure entry = failure_of(edit(kBase, R"~(G = [["0"], ["1"]])~", R"~(G = [["0"], [false]])~"));
  CHECK(entry.headline == "t.toml:27:14: error: entries of 'G' must be strings or numbers");
}

TEST_CASE("wrong matrix shapes") {
  SECTION("M with 3 columns") {
    const Failure f = failure_of(edit(kBase, R"~(M = [["1", "0"], ["0", "L^2 + q1^2"]])~",
                                      R"~(M = [["1", "0", "0"], ["0", "L^2 + q1^2", "0"]])~"));
    CHECK(f.headline == "t.toml:25:5: error: M must be 2 x 2 (n x n), got 2 x 3");
  }
  SECTION("ragged rows") {
    const Failure f = failure_of(edit(kBase, R"~(M = [["1", "0"], ["0", "L^2 + q1^2"]])~",
                                      R"~(M = [["1", "0"], ["0"]])~"));
    CHECK(f.headline == "t.toml:25:18: error: row 2 of M has 1 entries, but row 1 has 2");
  }
  SECTION("G with one column too many") {
    const Failure f = failure_of(edit(kBase, R"~(G = [["0"], ["1"]])~", R"~(G = [["0", "1"], ["1", "0"]])~"));
    CHECK(f.headline == "t.toml:27:5: error: G must be 2 x 1 (n x m), got 2 x 2");
  }
  SECTION("Phi not k x n") {
    const Failure f = failure_of(edit(kBase, R"~(Phi = [["q1_dot", "q2_ddot"]])~", R"~(Phi = [["q1_dot"], ["q2_ddot"]])~"));
    CHECK(f.headline == "t.toml:38:7: error: Phi must be 1 x 2 (k x n), got 2 x 1");
  }
  SECTION("a matrix that is not an array of rows") {
    const Failure f = failure_of(edit(kBase, R"~(Kv = [["kv"]])~", R"~(Kv = "kv")~"));
    CHECK(f.headline ==
          "t.toml:33:6: error: 'Kv' must be an array of rows, each an array of strings or numbers");
  }
}

TEST_CASE("M, M_d and Kv must be symmetric") {
  SECTION("M") {
    const Failure f = failure_of(edit(kBase, R"~(M = [["1", "0"], ["0", "L^2 + q1^2"]])~",
                                      R"~(M = [["1", "q1"], ["0", "L^2 + q1^2"]])~"));
    CHECK(f.headline == "t.toml:25:20: error: M must be symmetric: entry (1,2) is 'q1' but entry "
                        "(2,1) is '0'");
    CHECK(starts_with(f.at_caret, "\"0\", \"L^2"));
  }
  SECTION("M_d") {
    const Failure f = failure_of(edit(kBase, R"~(M_d = [["1", "0"], ["0", "1"]])~",
                                      R"~(M_d = [["1", "sqrt(L)"], [0.5, "1"]])~"));
    CHECK(f.headline == "t.toml:30:27: error: M_d must be symmetric: entry (1,2) is 'sqrt(L)' "
                        "but entry (2,1) is '0.5'");
    CHECK(starts_with(f.at_caret, "0.5"));
  }
  SECTION("Kv, with two inputs") {
    std::string text = edit(kBase, "[[inputs]]\nname = \"u\"\n",
                            "[[inputs]]\nname = \"u\"\n\n[[inputs]]\nname = \"w\"\n");
    text = edit(text, R"~(G = [["0"], ["1"]])~", R"~(G = [["1", "0"], ["0", "1"]])~");
    text = edit(text, R"~(Kv = [["kv"]])~", R"~(Kv = [["kv", "1"], ["0", "kv"]])~");
    const Failure f = failure_of(text);
    CHECK(f.headline ==
          "t.toml:36:21: error: Kv must be symmetric: entry (1,2) is '1' but entry (2,1) is '0'");
  }
}

TEST_CASE("G must have full column rank") {
  // Zero everywhere, though not symbolically: only the numeric rank sees it.
  const Failure f = failure_of(edit(kBase, R"~(G = [["0"], ["1"]])~",
                                    R"~(G = [["0"], ["sin(q2)^2 + cos(q2)^2 - 1"]])~"));
  CHECK(f.headline ==
        "t.toml:27:5: error: G must have full column rank 1 (m), but its numeric rank is 0 at "
        "q1 = 1.26501, q2 = 0.203426 (nominal parameters)");  // the first probe point
}

TEST_CASE("Phi must be affine in the accelerations") {
  const auto headline = [](const std::string& entry) {
    return failure_of(edit(kBase, R"~("q2_ddot"]])~", "\"" + entry + "\"]]")).headline;
  };
  CHECK(headline("q2_ddot^2") ==
        "t.toml:38:19: error: Phi must be affine in the accelerations: entry (1,2) 'q2_ddot^2' "
        "has a nonzero second derivative in q2_ddot");
  CHECK(headline("q1_ddot*q2_ddot") ==
        "t.toml:38:19: error: Phi must be affine in the accelerations: entry (1,2) "
        "'q1_ddot*q2_ddot' has a nonzero mixed derivative in q1_ddot and q2_ddot");
  CHECK(headline("sin(q2_ddot)") ==
        "t.toml:38:19: error: Phi must be affine in the accelerations: entry (1,2) "
        "'sin(q2_ddot)' has q2_ddot inside sin(...)");
  // abs has a zero second derivative in GiNaC: only the function test sees it
  CHECK(headline("abs(q1_ddot)") ==
        "t.toml:38:19: error: Phi must be affine in the accelerations: entry (1,2) "
        "'abs(q1_ddot)' has q1_ddot inside abs(...)");
  CHECK_NOTHROW(load_spec_text(edit(kBase, R"~("q2_ddot"]])~", R"~("q2_ddot*sin(q1) + q1_ddot/L"]])~"),
                               "t.toml"));
}

TEST_CASE("J2 is \"solve\" or a skew matrix") {
  SECTION("not skew") {
    const Failure f = failure_of(
        edit(kBase, R"~(J2 = "solve")~", R"~(J2 = [["0", "q1*p1"], ["q1*p1", "0"]])~"));
    CHECK(f.headline == "t.toml:32:24: error: J2 must be skew-symmetric: entry (2,1) is 'q1*p1', "
                        "not minus entry (1,2) 'q1*p1'");
  }
  SECTION("nonzero diagonal") {
    const Failure f = failure_of(
        edit(kBase, R"~(J2 = "solve")~", R"~(J2 = [["p1", "0"], ["0", "0"]])~"));
    CHECK(f.headline ==
          "t.toml:32:8: error: J2 must be skew-symmetric: diagonal entry (1,1) is 'p1', not 0");
  }
  SECTION("another string") {
    const Failure f = failure_of(edit(kBase, R"~(J2 = "solve")~", R"~(J2 = "slove")~"));
    CHECK(f.headline == R"~(t.toml:32:6: error: 'J2' must be "solve" or a matrix)~");
  }
}

TEST_CASE("law is \"paper\" or \"matched\"") {
  const Failure f = failure_of(edit(kBase, "gamma = [0.5]\n", "gamma = [0.5]\nlaw = \"matchd\"\n"));
  CHECK(f.headline ==
        R"~(t.toml:40:7: error: 'law' must be "paper" or "matched", got "matchd"; did you mean 'matched'?)~");
  const Spec s = load_spec_text(edit(kBase, "gamma = [0.5]\n", "gamma = [0.5]\nlaw = \"matched\"\n"), "t.toml");
  CHECK(s.law == AdaptiveLaw::Matched);
}

TEST_CASE("vector sizes") {
  SECTION("gamma has k entries") {
    const Failure f = failure_of(edit(kBase, "gamma = [0.5]", "gamma = [0.5, 1]"));
    CHECK(f.headline == "t.toml:39:9: error: gamma must have 1 entry (k), got 2");
  }
  SECTION("beta_hat0 has k entries") {
    const Failure f = failure_of(edit(kBase, "p0 = [0, 1]", "p0 = [0, 1]\nbeta_hat0 = []"));
    CHECK(f.headline == "t.toml:45:13: error: beta_hat0 must have 1 entry (k), got 0");
  }
  SECTION("beta_true has k entries") {
    const Failure f = failure_of(edit(kBase, "p0 = [0, 1]", "p0 = [0, 1]\nbeta_true = [1, 2]"));
    CHECK(f.headline == "t.toml:45:13: error: beta_true must have 1 entry (k), got 2");
  }
  SECTION("scenario gamma has k entries") {
    const Failure f = failure_of(edit(kBase, "p0 = [0, 1]", "p0 = [0, 1]\ngamma = [1, 2]"));
    CHECK(f.headline == "t.toml:45:9: error: gamma must have 1 entry (k), got 2");
  }
  SECTION("q0 has n entries") {
    const Failure f = failure_of(edit(kBase, R"~(q0 = [0, "pi/4"])~", "q0 = [0, 0, 0]"));
    CHECK(f.headline == "t.toml:43:6: error: q0 must have 2 entries (n), got 3");
  }
  SECTION("momenta has n names") {
    const Failure f = failure_of(edit(kBase, R"~(momenta = ["p1", "p2"])~", R"~(momenta = ["p1"])~"));
    CHECK(f.headline == "t.toml:2:11: error: momenta must have 2 entries (n), got 1");
  }
}

TEST_CASE("missing sections and keys") {
  SECTION("a design key") {
    const Failure f = failure_of(edit(kBase, "M_d = [[\"1\", \"0\"], [\"0\", \"1\"]]\n", ""));
    CHECK(f.headline == "t.toml:29:1: error: missing [design] key 'M_d'");
    CHECK(f.source_line == "[design]");
  }
  SECTION("a coordinate key") {
    const Failure f = failure_of(edit(kBase, "domain = [-2, 2]\n", ""));
    CHECK(f.headline == "t.toml:4:1: error: missing [[coordinates]] key 'domain'");
  }
  SECTION("a top-level key") {
    const Failure f = failure_of(edit(kBase, "name = \"demo\"\n", ""));
    CHECK(f.headline == "t.toml: error: missing top-level key 'name'");
  }
  SECTION("a section") {
    const std::string model = kBase.substr(kBase.find("[model]"), kBase.find("[design]") - kBase.find("[model]"));
    const Failure f = failure_of(edit(kBase, model, ""));
    CHECK(f.headline == "t.toml: error: missing section [model]");
  }
  SECTION("the inputs") {
    const Failure f = failure_of(edit(kBase, "[[inputs]]\nname = \"u\"\n", ""));
    CHECK(f.headline == "t.toml: error: missing section [[inputs]]");
  }
}

TEST_CASE("wrong TOML types") {
  CHECK(failure_of(edit(kBase, "domain = [-2, 2]", "domain = 3")).headline ==
        "t.toml:6:10: error: 'domain' must be an array of 2 numbers");
  CHECK(failure_of(edit(kBase, "domain = [-2, 2]", "domain = [1, 2, 3]")).headline ==
        "t.toml:6:10: error: 'domain' must be an array of 2 numbers");
  CHECK(failure_of(edit(kBase, "domain = [-2, 2]", "domain = [1, true]")).headline ==
        "t.toml:6:10: error: 'domain' must be an array of 2 numbers");
  CHECK(failure_of(edit(kBase, "positive = true", "positive = \"yes\"")).headline ==
        "t.toml:15:12: error: 'positive' must be true or false");
  CHECK(failure_of(edit(kBase, "name = \"q1\"", "name = 1")).headline ==
        "t.toml:5:8: error: 'name' must be a string");
  CHECK(failure_of(edit(kBase, "momenta = [\"p1\", \"p2\"]", "momenta = \"p1\"")).headline ==
        "t.toml:2:11: error: 'momenta' must be an array of strings");
  const std::string model = kBase.substr(kBase.find("[model]"), kBase.find("[design]") - kBase.find("[model]"));
  CHECK(failure_of(edit(edit(kBase, model, ""), "name = \"demo\"\n", "name = \"demo\"\nmodel = 1\n"))
            .headline == "t.toml:2:9: error: 'model' must be a table ([model])");
  CHECK(failure_of(edit(kBase, "[model]", "[modle]")).headline ==
        "t.toml:24:2: error: unknown top-level key 'modle'; did you mean 'model'?");
  CHECK(failure_of(edit(kBase, "value = 2", "value = [2]")).headline ==
        "t.toml:19:9: error: 'value' must be a number or a string with a constant expression");
  CHECK(failure_of(edit(kBase, "value = 2", "value = \"sqrt(-1)\"")).headline ==
        "t.toml:19:9: error: 'value' does not evaluate to a real number");
}

TEST_CASE("domains must have lo < hi") {
  CHECK(failure_of(edit(kBase, "domain = [-2, 2]", "domain = [2, -2]")).headline ==
        "t.toml:6:10: error: 'domain' must have lo < hi, got [2, -2]");
  CHECK(failure_of(edit(kBase, "q_star = [\"0\", \"0\"]", "q_star = [\"0\", \"0\"]\nmomentum_domain = [1, 1]"))
            .headline == "t.toml:35:19: error: 'momentum_domain' must have lo < hi, got [1, 1]");
}

TEST_CASE("unknown keys get a did-you-mean hint") {
  const Failure design = failure_of(edit(kBase, "M_d = ", "Md = "));
  CHECK(design.headline == "t.toml:30:1: error: unknown key 'Md' in [design]; did you mean 'M_d'?");
  CHECK(starts_with(design.at_caret, "Md ="));
  CHECK(failure_of(edit(kBase, "domain = [-2, 2]", "domain = [-2, 2]\nlable = \"x\"")).headline ==
        "t.toml:7:1: error: unknown key 'lable' in [[coordinates]]; did you mean 'label'?");
  CHECK(failure_of(edit(kBase, "name = \"demo\"", "name = \"demo\"\ntitel = \"x\"")).headline ==
        "t.toml:2:1: error: unknown top-level key 'titel'; did you mean 'title'?");
  CHECK(failure_of(edit(kBase, "name = \"s1\"", "name = \"s1\"\nzzz = 1")).headline ==
        "t.toml:43:1: error: unknown key 'zzz' in [[scenarios]]");
  CHECK(failure_of(edit(kBase, "set = { kv = 3, L = 2 }", "set = { kw = 3, L = 2 }")).headline ==
        "t.toml:45:9: error: 'kw' in 'set' is not a declared parameter, gain or design constant; did you mean 'kv'?");
}

TEST_CASE("names must be valid, unreserved and unique") {
  CHECK(failure_of(edit(kBase, "name = \"L\"", "name = \"for\"")).headline ==
        "t.toml:13:8: error: invalid name 'for' for a parameter: 'for' is a C/C++ keyword");
  CHECK(failure_of(edit(kBase, "name = \"q2\"", "name = \"q\"")).headline ==
        "t.toml:9:8: error: invalid name 'q' for a coordinate: 'q' is reserved for the generated code");
  CHECK(failure_of(edit(kBase, "name = \"L\"", "name = \"Pi\"")).headline ==
        "t.toml:13:8: error: invalid name 'Pi' for a parameter: 'Pi' is a GiNaC function or constant");
  CHECK(failure_of(edit(kBase, "name = \"demo\"", "name = \"ball-and-beam\"")).headline ==
        "t.toml:1:8: error: invalid name 'ball-and-beam' for the system: a name must match "
        "[A-Za-z][A-Za-z0-9_]*");
  CHECK(failure_of(edit(kBase, "name = \"L\"", "name = \"a__b\"")).headline ==
        "t.toml:13:8: error: invalid name 'a__b' for a parameter: names containing '__' are "
        "reserved in C++");
  CHECK(failure_of(edit(kBase, "name = \"kv\"", "name = \"L\"")).headline ==
        "t.toml:18:8: error: name 'L' of a gain is already used by a parameter");
  CHECK(failure_of(edit(kBase, "name = \"L\"", "name = \"q1_dot\"")).headline ==
        "t.toml:13:8: error: name 'q1_dot' of a parameter is already used by the velocity of "
        "coordinate 'q1'");
  CHECK(failure_of(edit(kBase, "[\"b1\"]", "[\"p1\"]")).headline ==
        "t.toml:37:15: error: name 'p1' of an uncertain parameter is already used by a momentum");
  CHECK(failure_of(edit(kBase, "[\"b1\"]", "[\"b\", \"b_hat\"]")).headline ==
        "t.toml:37:20: error: name 'b_hat' of an uncertain parameter is already used by the "
        "estimate of uncertain parameter 'b'");
  CHECK(failure_of(edit(kBase, "name = \"s1\"", "name = \"demo\"")).headline ==
        "t.toml:42:8: error: name 'demo' of a scenario is already used by the system");
  // Names become file names (lib<name>.so): 64 characters is the limit.
  const std::string longest(kMaxNameLength, 'a');
  CHECK(load_spec_text(edit(kBase, "name = \"demo\"", "name = \"" + longest + "\""), "t.toml").name ==
        longest);
  CHECK(failure_of(edit(kBase, "name = \"demo\"", "name = \"" + std::string(300, 'a') + "\"")).headline ==
        "t.toml:1:8: error: invalid name '" + std::string(300, 'a') +
            "' for the system: a name may have at most 64 characters, this one has 300");
  CHECK(failure_of(edit(kBase, "name = \"q1\"", "name = \"" + longest + "b\"")).headline ==
        "t.toml:5:8: error: invalid name '" + longest + "b' for a coordinate: a name may have at "
        "most 64 characters, this one has 65");
  // an input may be called u (it never enters an expression), a parameter not
  CHECK(failure_of(edit(kBase, "name = \"L\"", "name = \"u\"")).headline ==
        "t.toml:13:8: error: invalid name 'u' for a parameter: 'u' is reserved for the generated code");
}

TEST_CASE("free text must be safe to copy into generated code") {
  const auto label = [](const std::string& toml_value) {
    return failure_of(edit(kBase, "name = \"q1\"\n", "name = \"q1\"\nlabel = " + toml_value + "\n"));
  };
  const Failure comment = label(R"~("ball */ position")~");
  CHECK(comment.headline ==
        "t.toml:6:15: error: 'label' must not contain '*/' (it would end a C++ comment)");
  CHECK(starts_with(comment.at_caret, "*/"));
  const Failure backslash = label(R"~('a\b')~");
  CHECK(backslash.headline ==
        "t.toml:6:11: error: 'label' must not contain a backslash (it is copied into C++ string "
        "literals)");
  CHECK(starts_with(backslash.at_caret, "\\b"));
  // an escape: the caret cannot point inside, so it points at the string
  CHECK(label(R"~("a\tb")~").headline ==
        "t.toml:6:9: error: 'label' must not contain control characters");
  CHECK(label("\"\"\"two\nlines\"\"\"").headline ==
        "t.toml:6:9: error: 'label' must be a single line (it is copied into C++ comments)");
  CHECK(failure_of(edit(kBase, "p0 = [0, 1]", "p0 = [0, 1]\nclaims = [\"fine\", \"*/\"]")).headline ==
        "t.toml:45:20: error: 'claims' must not contain '*/' (it would end a C++ comment)");
}

TEST_CASE("scenario values") {
  SECTION("p0 and q_dot0 together") {
    const Failure f = failure_of(edit(kBase, "p0 = [0, 1]", "p0 = [0, 1]\nq_dot0 = [0, 0]"));
    CHECK(f.headline == "t.toml:45:10: error: give either 'p0' or 'q_dot0', not both");
  }
  SECTION("M(q0) singular") {
    const Failure f = failure_of(edit(kBase, "set = { kv = 3, L = 2 }", "set = { kv = 3, L = 0 }"));
    CHECK(f.headline == "t.toml:45:21: error: 'L' is declared positive, but 'set' gives it 0");
    const Failure singular =
        failure_of(edit(kBase, R"~(["0", "L^2 + q1^2"]])~", R"~(["0", "q1^2"]])~"));
    CHECK(singular.headline == "t.toml:44:6: error: cannot convert 'p0' to velocities: M(q0) is "
                               "singular with this scenario's parameters");
  }
  SECTION("t_end and gamma must be positive") {
    CHECK(failure_of(edit(kBase, "p0 = [0, 1]", "p0 = [0, 1]\nt_end = 0")).headline ==
          "t.toml:45:9: error: 't_end' must be positive, got 0");
    CHECK(failure_of(edit(kBase, "p0 = [0, 1]", "p0 = [0, 1]\ngamma = [-1]")).headline ==
          "t.toml:45:10: error: 'gamma' entries must be positive (Gamma = diag(gamma) > 0), "
          "entry 1 is -1");
    CHECK(failure_of(edit(kBase, "gamma = [0.5]", "gamma = [0]")).headline ==
          "t.toml:39:10: error: 'gamma' entries must be positive (Gamma = diag(gamma) > 0), "
          "entry 1 is 0");
  }
  SECTION("a positive parameter with a negative value") {
    CHECK(failure_of(edit(kBase, "value = 0.5", "value = -0.5")).headline ==
          "t.toml:14:9: error: parameter 'L' is declared positive, but its value is -0.5");
  }
}

TEST_CASE("fixture files in tests/data/bad") {
  const Failure typo = failure_of([] { load_spec(kBad + "design_key_typo.toml"); });
  CHECK(typo.headline == kBad + "design_key_typo.toml:63:1: error: unknown key 'Md' in [design]; "
                                "did you mean 'M_d'?");
  CHECK(typo.source_line == R"~(Md = [["sqrt(2)*sqrt(L^2 + q1^2)", "L^2 + q1^2"],)~");
}

// ------------------------------------------------------------ the pieces

TEST_CASE("parse_expression reports byte offsets in the text") {
  SymbolTable symbols;
  const GiNaC::realsymbol x("x");
  symbols.add("x", x, SymbolKind::Coordinate);
  const ExpressionField field{"F", {SymbolKind::Coordinate}};
  CHECK(parse_expression("2*x + 0.25", field, symbols) == 2 * x + GiNaC::numeric(1, 4));
  CHECK(parse_expression("pow(x, 2) - pi", field, symbols) == GiNaC::pow(x, 2) - GiNaC::Pi);
  // signs where GiNaC reads them right: at the start, after '(' and ','
  CHECK(parse_expression("-x^2 + 2*(-x) + pow(x, -2)", field, symbols) ==
        -GiNaC::pow(x, 2) - 2 * x + GiNaC::pow(x, -2));
  CHECK(parse_expression("x/2/x", field, symbols) == GiNaC::numeric(1, 2));
  try {
    parse_expression("x + y", field, symbols);
    FAIL("no error");
  } catch (const ExpressionError& e) {
    CHECK(e.offset() == 4);
    CHECK(std::string(e.what()) == "unknown symbol 'y' in F");
  }
}

TEST_CASE("exact numbers") {
  CHECK(exact_decimal("12") == 12);
  CHECK(exact_decimal("0.25") == GiNaC::numeric(1, 4));
  CHECK(exact_decimal(".5") == GiNaC::numeric(1, 2));
  CHECK(exact_decimal("3.") == 3);
  CHECK(exact_decimal("1e-3") == GiNaC::numeric(1, 1000));
  CHECK(exact_decimal("6.02E+23") == GiNaC::numeric(602) * GiNaC::pow(GiNaC::numeric(10), 21));
  CHECK_THROWS_AS(exact_decimal("1e"), std::invalid_argument);
  CHECK_THROWS_AS(exact_decimal("1e5000"), std::invalid_argument);
  CHECK(exact_double(0.1) == GiNaC::numeric(1, 10));
  CHECK(exact_double(-2.5) == GiNaC::numeric(-5, 2));
  CHECK(exact_double(1e-300) == GiNaC::pow(GiNaC::numeric(10), -300));
  CHECK_THROWS_AS(exact_double(INFINITY), std::invalid_argument);
}

TEST_CASE("identifiers and reserved words") {
  CHECK(is_cpp_identifier("q1_dot"));
  CHECK(is_cpp_identifier("_x"));
  CHECK(!is_cpp_identifier("1q"));
  CHECK(!is_cpp_identifier(""));
  CHECK(!is_cpp_identifier("a-b"));
  for (const char* word : {"int", "co_await", "char8_t", "requires", "xor_eq", "restrict", "q",
                           "beta_hat", "prm", "Eigen", "sin", "pi", "I", "Digits", "Euler"})
    CHECK(is_reserved_word(word));
  for (const char* word : {"L", "kv", "q1", "beta1", "Int"}) CHECK(!is_reserved_word(word));
  CHECK(name_problem("x1") == "");
  CHECK(name_problem("_x") == "a name must match [A-Za-z][A-Za-z0-9_]*");
  CHECK(name_problem("u", NameUse::Input) == "");
  CHECK(name_problem("int", NameUse::Input) == "'int' is a C/C++ keyword");
  NameRegistry names;
  CHECK(!names.claim("L", "a parameter"));
  CHECK(names.claim("L", "a gain") == std::optional<std::string>("a parameter"));
}

TEST_CASE("free text problems") {
  CHECK(!free_text_problem("ball position (m), 91.7 deg"));
  CHECK(free_text_problem("a\nb")->offset == 1);
  CHECK(free_text_problem("a\x7f")->what == "must not contain control characters");
  CHECK(free_text_problem("x */")->offset == 2);
  CHECK(!free_text_problem("x * /"));
}

TEST_CASE("did-you-mean hints") {
  CHECK(closest_name("Md", {"M_d", "V_d"}) == "M_d");
  CHECK(closest_name("x", {"u", "q1"}).empty());  // a one-letter name is no typo of another
  CHECK(closest_name("labl", {"name", "label", "unit"}) == "label");
  CHECK(closest_name("zzzz", {"name"}).empty());
  CHECK(did_you_mean("kw", {"kp", "kv"}) == "; did you mean 'kp'?");
  CHECK(did_you_mean("zzzz", {"kp"}).empty());
}

TEST_CASE("sec, csc and cot are read as 1/cos, 1/sin and 1/tan, whatever surrounds them") {
  SymbolTable symbols;
  const GiNaC::realsymbol x("x");
  symbols.add("x", x, SymbolKind::Coordinate);
  const ExpressionField field{"F", {SymbolKind::Coordinate}};
  CHECK(parse_expression("sec(x)", field, symbols) == 1 / GiNaC::cos(x));
  CHECK(parse_expression("2/csc(x)^2", field, symbols) == 2 * GiNaC::pow(GiNaC::sin(x), 2));
  CHECK(parse_expression("cot(x + sec(x))", field, symbols) ==
        1 / GiNaC::tan(x + 1 / GiNaC::cos(x)));
  CHECK_THROWS_WITH(parse_expression("sec(x, x)", field, symbols), "sec takes 1 argument, got 2");
}
