// runtime::run_simulate on the hand-written ball and beam: what it writes
// (CSV per controller that reads back as the trajectory, summary.json,
// summary.md beside the claims with --all), overrides, and that bad options
// are refused before anything is written.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fixtures/hand_ball_and_beam.hpp"
#include "run_budget.hpp"
#include "simulate_command.hpp"

namespace {

namespace fs = std::filesystem;
using namespace idapbc::runtime;

const idapbc_system& sys() { return *hand_ball_and_beam(); }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("idapbc_test_simulate_command_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  return d;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SimulateOptions short_runs(const fs::path& out) {
  SimulateOptions o;
  o.out_dir = out.string();
  o.plot = false;
  o.set = {"t_end=2"};
  return o;
}

}  // namespace

TEST_CASE("one scenario: a CSV per controller that reads back as the trajectory, and summary.json") {
  const fs::path dir = scratch("one");
  SimulateOptions o = short_runs(dir);
  o.scenario = "case2";
  o.set.push_back("beta_true=0.3,0.5,0.2,0.1");
  o.set.push_back("kv=5");
  std::ostringstream out, err;
  REQUIRE(run_simulate(sys(), o, out, err) == 0);
  CHECK_THAT(out.str(), Catch::Contains("case2 adaptive (paper law): ok, 201 rows") &&
                            Catch::Contains("case2 standard: ok, 201 rows"));

  // The CSV holds what simulate() computes, to the last digit.
  const ScenarioRuns runs = simulate_scenario(sys(), 1, o);
  const Trajectory& tr = runs.runs[0].integration.trajectory;
  std::istringstream csv(read(dir / "adaptive.csv"));
  std::string line;
  std::getline(csv, line);
  std::size_t row = 0;
  while (std::getline(csv, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (int c = 0; std::getline(cells, cell, ','); ++c)
      REQUIRE(std::stod(cell) == tr(row, c));  // shortest round trip: exact
    ++row;
  }
  CHECK(row == tr.rows());

  const nlohmann::json j = nlohmann::json::parse(read(dir / "summary.json"));
  CHECK(j["beta_true"]["beta4"] == 0.1);
  CHECK(j["prm"]["kv"] == 5);
  CHECK(j["t_end"] == 2);
  CHECK(j["overrides"].size() == 3);
  CHECK(j["controllers"]["standard"]["rows"] == 201);
  CHECK(j["controllers"]["adaptive"]["final_beta_hat"]["beta1"] ==
        tr(tr.rows() - 1, tr.layout().beta_hat(0)));
}

TEST_CASE("--all: a folder per scenario and summary.md with the claims beside the metrics") {
  const fs::path dir = scratch("all");
  SimulateOptions o = short_runs(dir);
  o.all = true;
  std::ostringstream out, err;
  REQUIRE(run_simulate(sys(), o, out, err) == 0);
  for (const char* s : {"case1", "case2", "case3"}) {
    CHECK(fs::exists(dir / s / "adaptive.csv"));
    CHECK(fs::exists(dir / s / "standard.csv"));
    CHECK(fs::exists(dir / s / "summary.json"));
  }
  const std::string md = read(dir / "summary.md");
  CHECK_THAT(md, Catch::Contains("| case1 | adaptive (paper law) | ok |") &&
                     Catch::Contains("ball settles in about 20 s |") &&
                     Catch::Contains("| case3 | standard | ok |") &&
                     Catch::Contains("keeps oscillating |") && Catch::Contains("`t_end=2`"));
  // A claim about one controller is not repeated on the other's row.
  const std::size_t standard_row = md.find("| case1 | standard |");
  REQUIRE(standard_row != std::string::npos);
  const std::string row = md.substr(standard_row, md.find('\n', standard_row) - standard_row);
  CHECK(row.find("about 20 s") == std::string::npos);
}

TEST_CASE("a failed run: exit 1, .failed.csv, failure in summary.json; others still written") {
  const fs::path dir = scratch("failed");
  SimulateOptions o = short_runs(dir);
  o.scenario = "case1";
  o.set.push_back("beta_true=0,0,0,0");  // adaptive loop singular at t = 0 (docs/mathematics.md §12)
  std::ostringstream out, err;
  CHECK(run_simulate(sys(), o, out, err) == 1);
  CHECK(fs::exists(dir / "adaptive.failed.csv"));
  CHECK(fs::exists(dir / "standard.csv"));
  const nlohmann::json j = nlohmann::json::parse(read(dir / "summary.json"));
  CHECK(j["controllers"]["adaptive"]["status"] == "failed");
  CHECK_THAT(j["controllers"]["adaptive"]["failure"].get<std::string>(), Catch::Contains("singular"));
  CHECK(j["controllers"]["standard"]["status"] == "ok");

  // Rerunning so that it succeeds removes the stale .failed.csv.
  o.set = {"t_end=2"};
  CHECK(run_simulate(sys(), o, out, err) == 0);
  CHECK_FALSE(fs::exists(dir / "adaptive.failed.csv"));
  CHECK(fs::exists(dir / "adaptive.csv"));
}

TEST_CASE("bad options are refused before anything is written") {
  const fs::path dir = scratch("bad");
  std::ostringstream out, err;
  SimulateOptions o = short_runs(dir);
  o.all = true;
  o.set.push_back("q0=0,9");  // q2 outside [-pi, pi]
  CHECK_THROWS_WITH(run_simulate(sys(), o, out, err), Catch::Contains("outside the domain"));
  o = short_runs(dir);
  CHECK_THROWS_WITH(run_simulate(sys(), o, out, err), Catch::Contains("choose one of"));
  o.scenario = "case1";
  o.integration.atol = -1;
  CHECK_THROWS_WITH(run_simulate(sys(), o, out, err), Catch::Contains("tolerances"));
  CHECK(parse_controller_selection("both") == ControllerSelection::Both);
  CHECK_THROWS_WITH(parse_law("Paper"), Catch::Contains("expected paper or matched"));
  CHECK_FALSE(fs::exists(dir));
}

// ------------------------------------------------------- result folders

TEST_CASE("a result folder holds one run: a second run replaces it as a whole") {
  const fs::path dir = scratch("replaced");
  SimulateOptions o = short_runs(dir);
  o.scenario = "case1";
  std::ostringstream out, err;
  REQUIRE(run_simulate(sys(), o, out, err) == 0);
  REQUIRE(fs::exists(dir / "adaptive.csv"));
  // Only the standard controller now: the adaptive CSV of the first run must
  // not stay beside the second run's summary.
  o.controllers = ControllerSelection::Standard;
  o.set = {"t_end=1"};
  REQUIRE(run_simulate(sys(), o, out, err) == 0);
  CHECK_FALSE(fs::exists(dir / "adaptive.csv"));
  CHECK(nlohmann::json::parse(read(dir / "summary.json"))["t_end"] == 1);
  // Nothing is left beside it: no staging or previous folder.
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    CHECK(e.path().filename().string().rfind(".replaced.", 0) == std::string::npos);
}

TEST_CASE("a folder with files idapbc did not write is not replaced") {
  const fs::path dir = scratch("foreign");
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine\n";
  SimulateOptions o = short_runs(dir);
  o.scenario = "case1";
  std::ostringstream out, err;
  CHECK_THROWS_WITH(run_simulate(sys(), o, out, err),
                    Catch::Contains("holds 'notes.txt', which idapbc did not write"));
  CHECK(read(dir / "notes.txt") == "mine\n");
  CHECK_FALSE(fs::exists(dir / "summary.json"));
}

TEST_CASE("temporaries of dead processes beside the results are removed by the next run") {
  const fs::path dir = scratch("stale");
  fs::create_directories(dir.parent_path());
  // A process that has exited: its pid names the stale temporaries.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  REQUIRE(waitpid(child, nullptr, 0) == child);
  const fs::path staging = dir.parent_path() / (".stale.tmp-" + std::to_string(child));
  fs::create_directories(staging);
  std::ofstream(staging / "adaptive.csv.part") << "t,q1\n0,";
  const fs::path file = dir.parent_path() / (".summary.md.tmp-" + std::to_string(child));
  std::ofstream(file) << "half";
  // One of a live process (this one's parent) stays, and so does one of
  // another name (the folder may be /tmp, shared with other programs).
  const fs::path live = dir.parent_path() / (".stale.tmp-" + std::to_string(::getppid()));
  std::ofstream(live) << "busy";
  const fs::path other = dir.parent_path() / (".other.tmp-" + std::to_string(child));
  std::ofstream(other) << "not ours";

  SimulateOptions o = short_runs(dir);
  o.scenario = "case1";
  std::ostringstream out, err;
  REQUIRE(run_simulate(sys(), o, out, err) == 0);
  CHECK_FALSE(fs::exists(staging));
  CHECK_FALSE(fs::exists(file));
  CHECK(fs::exists(live));
  CHECK(fs::exists(other));
  fs::remove(live);
  fs::remove(other);
}

TEST_CASE("work past the limits is refused with the estimate unless forced") {
  const fs::path dir = scratch("budget");
  std::ostringstream out, err;
  SimulateOptions o = short_runs(dir);
  o.scenario = "case1";
  o.set = {"t_end=1e12"};
  CHECK_THROWS_WITH(run_simulate(sys(), o, out, err),
                    Catch::Contains("too large: about 2e+14 output rows") && Catch::Contains("--force"));
  o.set = {"t_end=10"};
  o.integration.rate_hz = 1e9;
  CHECK_THROWS_WITH(run_simulate(sys(), o, out, err), Catch::Contains("2e+10 controller samples"));
  CHECK_FALSE(fs::exists(dir));
  // Within the limits, or forced, it runs.
  o.integration.rate_hz = 1e3;
  o.set = {"t_end=0.5"};
  CHECK(run_simulate(sys(), o, out, err) == 0);
  const WorkEstimate w = estimate_work(sys(), {scenario_setup(sys(), 0)}, 2, IntegrationOptions{});
  CHECK(w.output_rows == 2 * 10002);  // t_end = 100 at dt = 0.01, counted with one spare row
  CHECK(budget_problem(w).empty());
}
