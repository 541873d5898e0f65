// `idapbc init`: the skeleton it writes loads, fails `check` only where the
// user has work to do (V_d has no strict minimum), and init refuses bad names,
// bad sizes and existing files without writing anything.
#include <catch2/catch.hpp>

#include "spec/spec_loader.hpp"
#include "test_cli_run.hpp"

using namespace cli_test;

namespace {

/// The report line of the check titled `title` without the file:line:col a
/// FAIL line starts with, or "".
std::string report_line(const std::string& report, const std::string& title) {
  for (std::string line : lines_of(report)) {
    if (const auto at = line.find(": FAIL  "); at != std::string::npos) line.erase(0, at + 2);
    if (line.size() > 6 && line.compare(6, title.size(), title) == 0) return line;
  }
  return {};
}

}  // namespace

TEST_CASE("init writes systems/NAME.toml, which loads and fails check on V_d", "[cli][init]") {
  const ScratchDir dir;
  fs::create_directory(dir / "systems");
  const Run init = run_idapbc({"init", "pendulum_cart"}, dir.path());
  INFO(init.out << init.err);
  REQUIRE(init.exit_code == 0);
  CHECK(init.err.empty());
  CHECK(init.out == "wrote systems/pendulum_cart.toml (n = 2, m = 1): fill in [model] and "
                    "[design], then run\n  idapbc check systems/pendulum_cart.toml\n");
  REQUIRE(dir.files() == std::vector<std::string>{"systems/pendulum_cart.toml"});

  const idapbc::Spec spec = idapbc::load_spec((dir / "systems/pendulum_cart.toml").string());
  CHECK(spec.name == "pendulum_cart");
  CHECK(spec.n() == 2);
  CHECK(spec.m() == 1);
  CHECK(spec.k() == 2);  // viscous friction on each joint
  CHECK(spec.scenarios.size() == 1);
  // G = (0, 1)^T: the last coordinate is actuated.
  CHECK(spec.G.value(0, 0).is_zero());
  CHECK(spec.G.value(1, 0) == 1);

  const Run check = run_idapbc({"check", "systems/pendulum_cart.toml"}, dir.path());
  INFO(check.out << check.err);
  CHECK(check.exit_code == 1);
  CHECK(check.err.empty());
  // Everything the placeholders make true passes; the one thing they cannot
  // give, a strict minimum of V_d, fails and says so.
  for (const char* title : {"M symmetric, M(q*) > 0", "kinetic matching PDE",
                            "potential matching PDE", "grad V_d(q*) = 0"})
    CHECK(starts_with(report_line(check.out, title), "PASS"));
  CHECK(starts_with(report_line(check.out, "Hess V_d(q*) > 0"), "FAIL"));
  CHECK(check.out.find("q* is not a strict minimum of V_d") != std::string::npos);
  // The skeleton itself tells what to write.
  const std::string text = read_file(dir / "systems/pendulum_cart.toml");
  CHECK(text.find("`idapbc check` fails on \"Hess V_d(q*) > 0\" until V_d has a strict minimum")
        != std::string::npos);
}

TEST_CASE("init outside a checkout writes NAME.toml where the user is", "[cli][init]") {
  // A user's own project: no systems/ folder, no source tree around.
  const ScratchDir dir;
  const Run init = run_idapbc({"init", "arm"}, dir.path());
  INFO(init.out << init.err);
  REQUIRE(init.exit_code == 0);
  CHECK(init.err.empty());
  CHECK(init.out == "wrote arm.toml (n = 2, m = 1): fill in [model] and [design], then run\n"
                    "  idapbc check arm.toml\n");
  REQUIRE(dir.files() == std::vector<std::string>{"arm.toml"});
  CHECK(idapbc::load_spec((dir / "arm.toml").string()).name == "arm");
  // A second init of the same name refuses, as in a checkout.
  const Run again = run_idapbc({"init", "arm"}, dir.path());
  CHECK(again.exit_code == 2);
  CHECK(again.err == "arm.toml: error: already exists; not overwritten (choose another NAME or -o FILE)\n");
  // Once the project has a systems/ folder, that is where specs go.
  fs::create_directory(dir / "systems");
  REQUIRE(run_idapbc({"init", "arm"}, dir.path()).exit_code == 0);
  CHECK(dir.files() == std::vector<std::string>{"arm.toml", "systems/arm.toml"});
}

TEST_CASE("init sizes the skeleton with --dof and --inputs", "[cli][init]") {
  const ScratchDir dir;
  for (const auto& [n, m] : std::vector<std::pair<int, int>>{{1, 1}, {3, 2}, {4, 1}, {3, 3}}) {
    const std::string file = (dir / ("s" + std::to_string(n) + std::to_string(m) + ".toml")).string();
    INFO("n = " << n << ", m = " << m);
    const Run init = run_idapbc({"init", "sys", "--dof", std::to_string(n), "--inputs",
                             std::to_string(m), "-o", file});
    REQUIRE(init.exit_code == 0);
    const idapbc::Spec spec = idapbc::load_spec(file);
    CHECK(spec.n() == static_cast<std::size_t>(n));
    CHECK(spec.m() == static_cast<std::size_t>(m));
    CHECK(spec.momenta.size() == static_cast<std::size_t>(n));
    // The last m coordinates are actuated: G = [0; I_m].
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j)
        CHECK(spec.G.value(i, j) == (i == n - m + j ? 1 : 0));
    CHECK(spec.Kv.value.rows() == static_cast<unsigned>(m));
  }
  // n = 3, m = 2 goes through check to the same Hessian failure.
  const Run check = run_idapbc({"check", (dir / "s32.toml").string()});
  INFO(check.out << check.err);
  CHECK(check.exit_code == 1);
  CHECK(starts_with(report_line(check.out, "kinetic matching PDE"), "PASS"));
  CHECK(starts_with(report_line(check.out, "Hess V_d(q*) > 0"), "FAIL"));
}

TEST_CASE("init refuses to overwrite an existing file", "[cli][init]") {
  const ScratchDir dir;
  const std::string file = (dir / "mine.toml").string();
  REQUIRE(run_idapbc({"init", "mine", "-o", file}).exit_code == 0);
  write_file(file, "# my edits\n");
  const Run again = run_idapbc({"init", "mine", "-o", file});
  CHECK(again.exit_code == 2);
  CHECK(again.out.empty());
  CHECK(again.err == file + ": error: already exists; not overwritten (choose another NAME or -o FILE)\n");
  CHECK(read_file(file) == "# my edits\n");
}

TEST_CASE("init rejects bad names, sizes and directories, writing nothing", "[cli][init]") {
  const ScratchDir dir;
  fs::create_directory(dir / "systems");
  struct Case {
    std::vector<std::string> args;
    std::string err;
  };
  const std::vector<Case> cases = {
      {{"init", "2link"},
       "idapbc init: error: invalid NAME '2link': a name must match [A-Za-z][A-Za-z0-9_]*\n"},
      {{"init", "cart-pole"},
       "idapbc init: error: invalid NAME 'cart-pole': a name must match [A-Za-z][A-Za-z0-9_]*\n"},
      {{"init", "class"}, "idapbc init: error: invalid NAME 'class': 'class' is a C/C++ keyword\n"},
      {{"init", "sin"},
       "idapbc init: error: invalid NAME 'sin': 'sin' is a GiNaC function or constant\n"},
      {{"init", "a__b"},
       "idapbc init: error: invalid NAME 'a__b': names containing '__' are reserved in C++\n"},
      {{"init", "bad\nname"},
       "idapbc init: error: invalid NAME 'bad\\x0aname': a name must match [A-Za-z][A-Za-z0-9_]*\n"},
      {{"init", "q1"},
       "idapbc init: error: invalid NAME 'q1': the skeleton uses that name for one of its "
       "symbols\n"},
      {{"init", "arm", "--dof", "0"}, "idapbc init: error: --dof must be at least 1, got 0\n"},
      {{"init", "arm", "--dof", "2", "--inputs", "3"},
       "idapbc init: error: --inputs must be between 1 and --dof (2), got 3\n"},
      {{"init", "arm", "--inputs", "0"},
       "idapbc init: error: --inputs must be between 1 and --dof (2), got 0\n"},
      {{"init", "arm", "-o", "nowhere/arm.toml"},
       "nowhere/arm.toml: error: directory 'nowhere' does not exist\n"},
  };
  for (const Case& c : cases) {
    INFO(c.args[1]);
    const Run r = run_idapbc(c.args, dir.path());
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err == c.err);
  }
  CHECK(dir.files().empty());
}
