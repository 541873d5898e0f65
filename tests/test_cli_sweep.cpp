// `idapbc sweep` end to end, through the real executable on the shipped
// ball and beam (small grids, short t_end): the files do not depend on the
// thread count, shards merged equal the whole sweep, a sweep killed partway
// resumes to the same files, a plan file gives the same sweep as the command
// line, bad input exits 2 with one line and nothing written, and the basin
// figures draw without a gnuplot warning.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "test_cli_run.hpp"

namespace {

using namespace cli_test;

// 24 runs of t_end seconds.
std::vector<std::string> sweep_args(const fs::path& out, std::vector<std::string> extra = {},
                                    const std::string& t_end = "5") {
  std::vector<std::string> args{
      "sweep",  reference_spec_path(),   "--scenario", "case1",
      "--set",  "t_end=" + t_end,        "--axis",     "q0[1]=grid:-1:1:3",
      "--axis", "q0[2]=grid:-1.5:1.5:4", "--no-plot"};
  args.push_back("--out");
  args.push_back(out.string());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

void check_same_results(const fs::path& a, const fs::path& b) {
  for (const char* name : {"runs.csv", "summary.json", "sweep.json"}) {
    INFO(name);
    CHECK(read_file(a / name) == read_file(b / name));
  }
}

}  // namespace

TEST_CASE("the results do not depend on the thread count", "[sweep]") {
  const ScratchDir dir;
  const Run one = run_idapbc(sweep_args(dir / "one", {"--threads", "1"}));
  INFO(one.err);
  REQUIRE(one.exit_code == 0);
  const Run two = run_idapbc(sweep_args(dir / "two", {"--threads", "2"}));
  REQUIRE(two.exit_code == 0);
  check_same_results(dir / "one", dir / "two");
  const std::vector<std::string> rows = lines_of(read_file(dir / "one" / "runs.csv"));
  REQUIRE(rows.size() == 1 + 3 * 4 * 2);
  CHECK(starts_with(rows[0], "run,controller,q0[1],q0[2],outcome,"));
  CHECK(starts_with(rows[1], "0,paper,-1,-1.5,"));
  CHECK(starts_with(rows[2], "1,standard,-1,-1.5,"));
  const auto summary = nlohmann::json::parse(read_file(dir / "one" / "summary.json"));
  CHECK(summary.at("runs") == 24);
  CHECK(summary.at("controllers").at("standard").at("runs") == 12);
  CHECK(summary.at("certificate").at("available") == true);
  // The journal is gone once the files are in place.
  CHECK_FALSE(fs::exists(dir / "one" / "journal.csv"));
}

TEST_CASE("shards merged equal the whole sweep", "[sweep]") {
  const ScratchDir dir;
  REQUIRE(run_idapbc(sweep_args(dir / "whole")).exit_code == 0);
  for (const char* shard : {"0/3", "1/3"})
    REQUIRE(run_idapbc(sweep_args(dir / "parts", {"--shard", shard})).exit_code == 0);
  // A shard of another folder: merge takes several folders.
  REQUIRE(run_idapbc(sweep_args(dir / "other", {"--shard", "2/3"})).exit_code == 0);
  CHECK(fs::exists(dir / "parts" / "runs.shard-0-of-3.csv"));
  CHECK_FALSE(fs::exists(dir / "parts" / "runs.csv"));
  // Without shard 2 the merge is refused.
  const Run incomplete = run_idapbc({"sweep", "merge", (dir / "parts").string(), "--no-plot"});
  CHECK(incomplete.exit_code == 2);
  CHECK_THAT(incomplete.err, Catch::Contains("shard 2 of 3 is missing"));
  CHECK_FALSE(fs::exists(dir / "parts" / "runs.csv"));
  const Run merged =
      run_idapbc({"sweep", "merge", (dir / "parts").string(), (dir / "other").string(), "--out",
                  (dir / "merged").string(), "--no-plot"});
  INFO(merged.err);
  REQUIRE(merged.exit_code == 0);
  check_same_results(dir / "whole", dir / "merged");
}

TEST_CASE("a killed sweep resumes to the same files without redoing its runs", "[sweep]") {
  const ScratchDir dir;
  // Long enough runs that SIGTERM comes partway.
  std::vector<std::string> argv_text = sweep_args(dir / "killed", {"--threads", "1"}, "40");
  argv_text.insert(argv_text.begin(), IDAPBC_EXE);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    execv(argv[0], argv.data());
    _exit(127);
  }
  // Wait for a few rows in the journal, then kill it.
  const fs::path journal = dir / "killed" / "journal.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(journal) && lines_of(read_file(journal)).size() >= 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  const std::size_t kept = lines_of(read_file(journal)).size();
  REQUIRE(kept >= 3);
  REQUIRE(kept < 24);
  CHECK_FALSE(fs::exists(dir / "killed" / "runs.csv"));

  const Run resumed = run_idapbc(sweep_args(dir / "killed", {"--resume"}, "40"));
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  // The journal's whole lines were kept (a last line cut by the kill is redone).
  const std::smatch m = [&] {
    std::smatch match;
    std::regex_search(resumed.out, match, std::regex(R"((\d+) kept from an earlier run)"));
    return match;
  }();
  REQUIRE(m.size() == 2);
  const std::size_t reused = std::stoul(m[1]);
  CHECK(reused + 1 >= kept);
  CHECK(reused <= kept);
  REQUIRE(run_idapbc(sweep_args(dir / "whole", {}, "40")).exit_code == 0);
  check_same_results(dir / "whole", dir / "killed");
}

TEST_CASE("a plan file is the same sweep as its command line", "[sweep]") {
  const ScratchDir dir;
  write_file(dir / "plan.toml",
             "scenario = \"case1\"\n"
             "controllers = [\"paper\", \"standard\"]\n"
             "set = [\"t_end=5\"]\n"
             "[[axis]]\nname = \"q0[1]\"\ngrid = [-1, 1, 3]\n"
             "[[axis]]\nname = \"q0[2]\"\ngrid = [\"-1.5\", 1.5, 4]\n");
  REQUIRE(run_idapbc(sweep_args(dir / "cli")).exit_code == 0);
  const Run file =
      run_idapbc({"sweep", reference_spec_path(), "--plan", (dir / "plan.toml").string(), "--out",
                  (dir / "file").string(), "--no-plot"});
  INFO(file.err);
  REQUIRE(file.exit_code == 0);
  check_same_results(dir / "cli", dir / "file");
}

TEST_CASE("a stiff integrator gives the same outcomes and is part of the plan", "[sweep]") {
  const ScratchDir dir;
  REQUIRE(run_idapbc(sweep_args(dir / "dopri5")).exit_code == 0);
  const Run stiff = run_idapbc(sweep_args(dir / "rosenbrock4", {"--integrator", "rosenbrock4"}));
  INFO(stiff.err);
  REQUIRE(stiff.exit_code == 0);
  const std::vector<std::string> a = lines_of(read_file(dir / "dopri5" / "runs.csv"));
  const std::vector<std::string> b = lines_of(read_file(dir / "rosenbrock4" / "runs.csv"));
  REQUIRE(a.size() == b.size());
  const auto outcome = [](const std::string& row) {  // run,controller,q0[1],q0[2],outcome,...
    std::size_t at = 0;
    for (int comma = 0; comma < 4; ++comma) at = row.find(',', at) + 1;
    return row.substr(at, row.find(',', at) - at);
  };
  for (std::size_t i = 1; i < a.size(); ++i) CHECK(outcome(a[i]) == outcome(b[i]));
  // The method is part of the plan: a folder of the dopri5 sweep is refused.
  const Run other = run_idapbc(sweep_args(dir / "dopri5", {"--integrator", "rosenbrock4"}));
  CHECK(other.exit_code == 2);
}

TEST_CASE("bad input exits 2 with one line and writes nothing", "[sweep]") {
  const ScratchDir dir;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--axis", "nope=grid:0:1:3"}, "unknown name 'nope'"},
      {{"--axis", "kv=grid:1:1:3"}, "an empty range"},
      {{"--axis", "kv=grid:1:2:0"}, "a grid of 0 points"},
      {{"--axis", "kv=uniform:1:1", "--samples", "4"}, "an empty range"},
      {{"--axis", "L=grid:-1:1:3"}, "declared positive"},
      {{"--shard", "3/3"}, "K must be 0 to 2"},
      {{"--shard", "0/0"}, "N must be at least 1"},
      {{"--shard", "x"}, "expected K/N"},
      {{"--controllers", "paper,best"}, "unknown controller 'best'"},
      {{"--axis", "kv=steps:1:2"}, "unknown kind 'steps'"},
      {{"--integrator", "euler"}, "unknown integrator 'euler'"},
  };
  for (const auto& [extra, message] : cases) {
    INFO(message);
    const Run r = run_idapbc(sweep_args(dir / "out", extra));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(message));
    CHECK(lines_of(r.err).size() == 1);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  // A folder that holds a different sweep is refused and left as it is.
  REQUIRE(run_idapbc(sweep_args(dir / "taken")).exit_code == 0);
  const std::string before = read_file(dir / "taken" / "runs.csv");
  const Run other = run_idapbc(sweep_args(dir / "taken", {"--axis", "kv=values:1,2"}));
  CHECK(other.exit_code == 2);
  CHECK_THAT(other.err, Catch::Contains("holds a different sweep"));
  CHECK(read_file(dir / "taken" / "runs.csv") == before);
  // And so is a folder of someone else's files.
  fs::create_directories(dir / "mine");
  write_file(dir / "mine" / "notes.txt", "mine\n");
  const Run foreign = run_idapbc(sweep_args(dir / "mine"));
  CHECK(foreign.exit_code == 2);
  CHECK(dir.files() == std::vector<std::string>{"mine/notes.txt", "taken/runs.csv",
                                                "taken/summary.json", "taken/sweep.json"});
}

TEST_CASE("basin figures draw without a gnuplot warning, with or without a contour", "[sweep]") {
  const ScratchDir dir;
  const auto sweep = [&](const std::string& name, const std::string& q1, const std::string& q2,
                         const std::string& t_end, const std::string& tolerance) {
    const Run r = run_idapbc({"sweep", reference_spec_path(), "--scenario", "case1", "--set",
                              "t_end=" + t_end, "--tolerance", tolerance, "--axis",
                              "q0[1]=grid:" + q1, "--axis", "q0[2]=grid:" + q2, "--out",
                              (dir / name).string()});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("warning") == std::string::npos);
    CHECK(fs::exists(dir / name / "basin_standard.png"));
    CHECK(fs::exists(dir / name / "basin_paper.png"));
    return read_file(dir / name / "basin_standard.gp");
  };
  // A window of 1 cm and 0.01 rad around q*, inside the certified set, and
  // runs of 1 s, too short to settle: no contour to draw and no settling
  // time to colour, both of which gnuplot used to warn about.
  const std::string small = sweep("small", "-0.01:0.01:2", "-0.01:0.01:2", "1", "1e-3");
  CHECK_THAT(small, Catch::Contains("set cbrange [0:1]") &&
                        Catch::Contains("keyentry with lines") &&
                        Catch::Contains("(standard, nominal plant), all of this window"));
  CHECK(small.find("set contour") == std::string::npos);
  // The window of the other tests crosses the certified set's boundary, and
  // within 0.5 of q* after 100 s most runs count as converged.
  const std::string wide = sweep("wide", "-1:1:3", "-1.6:1.6:4", "100", "0.5");
  CHECK_THAT(wide, Catch::Contains("set contour") &&
                       Catch::Contains("basin_standard_contour.dat") &&
                       Catch::Contains("set cbrange [0:*]"));
  CHECK(wide.find("keyentry") == std::string::npos);
}
