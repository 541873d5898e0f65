// The one exit policy of every command (generator/cli/exit_codes.hpp,
// docs/spec-format.md "Exit codes"): 0 success, 1 a check failed, 2 bad input
// (the spec, the command line, what the user controls around a run), 3 an
// internal error, which names itself a bug and gives the version.
#include <catch2/catch.hpp>

#include "test_cli_run.hpp"

using namespace cli_test;

TEST_CASE("exit 0 for a design that verifies", "[cli][exit]") {
  const Run r = run_idapbc({"check", reference_spec_path()});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
}

TEST_CASE("exit 1 when a check fails", "[cli][exit]") {
  const ScratchDir dir;
  std::string text = read_file(reference_spec_path());
  // q* off the minimum of V_d: grad V_d(q*) = 0 fails.
  const std::string from = "q_star = [\"0\", \"0\"]";
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), "q_star = [\"0.1\", \"0\"]");
  write_file(dir / "ball_and_beam.toml", text);
  const Run r = run_idapbc({"check", "ball_and_beam.toml"}, dir.path());
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("FAIL") != std::string::npos);
}

TEST_CASE("exit 2 for bad input: the spec, the command line, run options", "[cli][exit]") {
  const ScratchDir dir;
  struct Case {
    std::vector<std::string> args;
    std::string err;  ///< a part of stderr
  };
  const std::vector<Case> cases = {
      {{"check", "missing.toml"}, "missing.toml"},            // InputError
      {{"check", reference_spec_path(), "--frobnicate"}, "--frobnicate"},  // CLI11
      {{"frobnicate"}, "A subcommand is required"},            // CLI11
      {{"simulate", reference_spec_path(), "--scenario", "nope", "--no-plot"},
       "idapbc: error: ball_and_beam has no scenario 'nope'"},  // runtime::UserError
      {{"simulate", reference_spec_path(), "--set", "kv", "--no-plot"},
       "idapbc: error: --set 'kv': expected NAME=VALUE"},       // runtime::UserError (cli)
  };
  for (const Case& c : cases) {
    INFO(c.args.front() << " " << c.args.back());
    const Run r = run_idapbc(c.args, dir.path());
    INFO(r.out << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(c.err) != std::string::npos);
    CHECK(r.err.find("internal error") == std::string::npos);
  }
  CHECK(dir.files().empty());
}

TEST_CASE("exit 3 for an internal error, such as a GiNaC exception (test hook)", "[cli][exit]") {
  // IDAPBC_TEST_INTERNAL_ERROR=1 is a test hook of main.cpp: it throws a
  // GiNaC::pole_error where the subcommand would run.
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", reference_spec_path()},
        std::vector<std::string>{"simulate", reference_spec_path(), "--no-plot"}}) {
    const ScratchDir dir;
    const Run r = run_idapbc(args, dir.path(), {"IDAPBC_TEST_INTERNAL_ERROR=1"});
    INFO(r.out << r.err);
    CHECK(r.exit_code == 3);
    CHECK(r.err.find("idapbc: internal error: ") == 0);
    CHECK(r.err.find("IDAPBC_TEST_INTERNAL_ERROR=1 (test hook)") != std::string::npos);
    CHECK(r.err.find(std::string("this is a bug in idapbc ") + IDAPBC_VERSION) != std::string::npos);
    CHECK(dir.files().empty());
  }
  // Any other value leaves the program alone.
  CHECK(run_idapbc({"check", reference_spec_path()}, fs::current_path(),
                   {"IDAPBC_TEST_INTERNAL_ERROR=0"}).exit_code == 0);
}

TEST_CASE("--help of the program and of each command documents the exit codes", "[cli][exit]") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, std::vector<std::string>{"check", "--help"},
        std::vector<std::string>{"simulate", "--help"}, std::vector<std::string>{"init", "--help"}}) {
    const Run r = run_idapbc(args);
    INFO(args.front() << "\n" << r.out);
    CHECK(r.exit_code == 0);
    for (const char* line : {"Exit status:", "  0  success", "  1  a check failed", "  2  bad input",
                             "  3  internal error: a bug in idapbc", "IDAPBC_CACHE_DIR"})
      CHECK(r.out.find(line) != std::string::npos);
  }
}
