// `idapbc simulate` end to end, through the real executable: the shipped
// ball and beam (the README's main command), the cached compile path for a
// spec that is not shipped (tests/data/cached_ball_and_beam.toml), and the
// exit codes 0 / 1 / 2 with their one-line messages.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "simulate_run.hpp"

namespace {

namespace fs = std::filesystem;

using simulate_run::quote;
using simulate_run::read;
using simulate_run::Run;

const fs::path& scratch() {
  static const fs::path dir = simulate_run::make_scratch("idapbc_test_simulate");
  return dir;
}

Run idapbc(const std::string& args) {
  return simulate_run::idapbc_in(scratch(), args, scratch() / "cache");
}

std::string spec(const std::string& name) {
  return quote(std::string(IDAPBC_SOURCE_DIR) + "/systems/" + name + ".toml");
}

// Rows of a CSV file as numbers, header dropped.
std::vector<std::vector<double>> csv_rows(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("the README's main command: ball and beam case 1, both controllers, CSV, JSON, PNG") {
  const fs::path dir = scratch() / "case1";
  const Run r = idapbc("simulate " + spec("ball_and_beam") + " --scenario case1 --out " +
                       quote(dir.string()));
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("case1 adaptive (paper law): ok, 10001 rows") &&
                        Catch::Contains("case1 standard: ok, 10001 rows"));
  CHECK(r.err.find("cache") == std::string::npos);  // shipped: the builtin table, no compile

  const std::string header = read(dir / "adaptive.csv").substr(0, 200);
  CHECK(header.rfind("t,q1,q2,q1_dot,q2_dot,p1,p2,u,beta1_hat,beta2_hat,beta3_hat,beta4_hat,H_d,"
                     "H_d_star,y_d1,dHd_star_dt_measured,dHd_star_dt_predicted\n",
                     0) == 0);
  CHECK(csv_rows(dir / "standard.csv").size() == 10001);

  const nlohmann::json summary = nlohmann::json::parse(read(dir / "summary.json"));
  CHECK(summary["system"] == "ball_and_beam");
  CHECK(summary["controllers"]["adaptive"]["status"] == "ok");
  CHECK(summary["controllers"]["standard"]["coordinates"]["q2"]["settling_time"].is_number());
  CHECK(summary["beta_true"]["beta4"] == 0.05);

  for (const char* figure : {"coordinate_q1", "coordinate_q2", "input_u", "estimates", "phase_q1",
                             "phase_q2", "energy"}) {
    INFO(figure);
    const std::string png = read(dir / (std::string(figure) + ".png"));
    REQUIRE(png.size() > 1000);
    CHECK(png.compare(1, 3, "PNG") == 0);
    CHECK(fs::exists(dir / (std::string(figure) + ".gp")));  // the script stays beside it
  }
}

TEST_CASE("a spec that is not shipped is generated, compiled, cached and reused") {
  const std::string data = quote(std::string(IDAPBC_TEST_DATA) + "/cached_ball_and_beam.toml");
  const fs::path out1 = scratch() / "cached1", out2 = scratch() / "cached2";
  const Run first = idapbc("simulate " + data + " --no-plot --out " + quote(out1.string()));
  INFO(first.out << first.err);
  REQUIRE(first.status == 0);
  CHECK_THAT(first.err, Catch::Contains("compiling cached_ball_and_beam"));

  // One cache entry, <name>-<spec hash>-<version>, holding the generated code.
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(scratch() / "cache")) entries.push_back(e.path());
  REQUIRE(entries.size() == 1);
  const fs::path so = entries[0] / "libcached_ball_and_beam.so";
  CHECK(entries[0].filename().string().rfind("cached_ball_and_beam-", 0) == 0);
  CHECK(fs::exists(entries[0] / "cached_ball_and_beam_system.cpp"));
  REQUIRE(fs::exists(so));
  const auto built = fs::last_write_time(so);

  const Run second = idapbc("simulate " + data + " --no-plot --out " + quote(out2.string()));
  INFO(second.out << second.err);
  REQUIRE(second.status == 0);
  CHECK_THAT(second.err, Catch::Contains("using the cached build"));
  CHECK(second.err.find("compiling") == std::string::npos);
  CHECK(fs::last_write_time(so) == built);
  CHECK(read(out1 / "adaptive.csv") == read(out2 / "adaptive.csv"));

  // Same mathematics as the shipped code: the same trajectories.
  const fs::path shipped = scratch() / "shipped_case2";
  REQUIRE(idapbc("simulate " + spec("ball_and_beam") +
                 " --scenario case2 --set t_end=5 --no-plot --out " + quote(shipped.string()))
              .status == 0);
  for (const char* run : {"adaptive.csv", "standard.csv"}) {
    const auto a = csv_rows(out1 / run), b = csv_rows(shipped / run);
    REQUIRE(a.size() == b.size());
    double gap = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
      for (std::size_t c = 0; c < a[r].size(); ++c)
        gap = std::max(gap, std::abs(a[r][c] - b[r][c]) / (1 + std::abs(b[r][c])));
    CHECK(gap < 1e-9);
  }
}

TEST_CASE("exit codes: 1 for a failed run or a failing design, 2 for bad input") {
  SECTION("a singular loop: exit 1, the rows kept in adaptive.failed.csv") {
    const fs::path dir = scratch() / "singular";
    const Run r = idapbc("simulate " + spec("ball_and_beam") +
                         " --scenario case1 --set beta_true=0,0,0,0 --controller adaptive "
                         "--no-plot --out " + quote(dir.string()));
    CHECK(r.status == 1);
    CHECK_THAT(r.out, Catch::Contains("FAILED") && Catch::Contains("singular"));
    CHECK(fs::exists(dir / "adaptive.failed.csv"));
    CHECK(nlohmann::json::parse(read(dir / "summary.json"))["controllers"]["adaptive"]["status"] ==
          "failed");
  }
  SECTION("a design that fails its checks: exit 1, the report, nothing simulated") {
    // V_d without the 1/sqrt(2) of the paper's eq. (39) does not solve the potential PDE.
    std::string text = read(std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml");
    const std::string right = "asinh(q1/L)/sqrt(2)";
    text.replace(text.find(right), right.size(), "asinh(q1/L)");
    const std::string name = "name = \"ball_and_beam\"";
    text.replace(text.find(name), name.size(), "name = \"wrong_vd\"");
    const fs::path bad = scratch() / "wrong_vd.toml";
    std::ofstream(bad) << text;
    const Run r = idapbc("simulate " + quote(bad.string()) + " --scenario case1 --no-plot --out " +
                         quote((scratch() / "wrong_vd").string()));
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("FAIL") && Catch::Contains("fails its checks"));
    CHECK_FALSE(fs::exists(scratch() / "wrong_vd"));
  }
  SECTION("bad input: exit 2, one line, nothing written") {
    const fs::path dir = scratch() / "bad";
    const std::string base = "simulate " + spec("ball_and_beam") + " --no-plot --out " +
                             quote(dir.string()) + " ";
    struct Case {
      std::string args, message;
    };
    for (const Case& c : std::vector<Case>{
             {"--scenario case9", "has no scenario 'case9'; scenarios: case1, case2, case3"},
             {"", "choose one of case1, case2, case3"},
             {"--scenario case1 --set kvv=5", "unknown name 'kvv' (did you mean 'kv'?)"},
             {"--scenario case1 --set beta_true=1,2", "beta_true expects 4 comma-separated values, got 2"},
             {"--scenario case1 --set gamma1=-1", "gamma1 must be positive"},
             {"--scenario case1 --set q0=0,4", "outside the domain"},
             {"--scenario case1 --rtol 0", "tolerances must be positive"},
         }) {
      INFO(c.args);
      const Run r = idapbc(base + c.args);
      CHECK(r.status == 2);
      CHECK_THAT(r.err, Catch::Contains(c.message));
      CHECK(r.err.find('\n') == r.err.size() - 1);
      CHECK_FALSE(fs::exists(dir));
    }
    // Option syntax is CLI11's business (its message has a help hint line).
    const Run law = idapbc(base + "--scenario case1 --law fast");
    CHECK(law.status == 2);
    CHECK_THAT(law.err, Catch::Contains("--law"));
    CHECK_FALSE(fs::exists(dir));
    const Run missing = idapbc("simulate " + quote((scratch() / "nope.toml").string()));
    CHECK(missing.status == 2);
  }
}

TEST_CASE("no free text of a spec reaches a shell or gnuplot's command substitution") {
  // Every label, unit and title of the test copy of ball and beam replaced
  // by text that a shell or gnuplot would run; simulate must compile the
  // generated code, draw every figure and create none of the marker files.
  const fs::path dir = scratch() / "hostile";
  fs::create_directories(dir);
  const std::string marker = (dir / "owned").string();
  const std::vector<std::string> payloads = {
      "`touch " + marker + "-backquote`",
      "$(touch " + marker + "-dollar); touch " + marker + "-semicolon",
      "system(\\\"touch " + marker + "-system\\\") eval \\\"! touch " + marker + "-bang\\\"",
      "100% 'single' \\\"double\\\" @macro %s",
  };
  std::istringstream in(read(std::string(IDAPBC_TEST_DATA) + "/cached_ball_and_beam.toml"));
  std::string text, line;
  int next = 0;
  auto payload = [&] { return payloads[static_cast<std::size_t>(next++) % payloads.size()]; };
  while (std::getline(in, line)) {
    for (const char* key : {"title = ", "label = ", "unit = "})
      if (line.rfind(key, 0) == 0) line = key + ("\"x " + payload() + "\"");
    if (line.rfind("labels = ", 0) == 0)
      line = "labels = [\"" + payload() + "\", \"" + payload() + "\", \"" + payload() + "\", \"" +
             payload() + "\"]";
    if (line.rfind("name = \"cached_ball_and_beam\"", 0) == 0) line = "name = \"hostile_text\"";
    text += line + "\n";
  }
  REQUIRE(next > 12);
  const fs::path spec_file = scratch() / "hostile_text.toml";
  std::ofstream(spec_file) << text;
  const Run r = idapbc("simulate " + quote(spec_file.string()) + " --out " +
                       quote((dir / "results").string()));
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("gnuplot failed") == std::string::npos);
  int scripts = 0;  // every figure drawn
  for (const auto& f : fs::directory_iterator(dir / "results"))
    if (f.path().extension() == ".gp") {
      ++scripts;
      CHECK(fs::exists(fs::path(f.path()).replace_extension(".png")));
    }
  CHECK(scripts >= 7);
  for (const auto& f : fs::recursive_directory_iterator(scratch()))
    CHECK(f.path().filename().string().rfind("owned", 0) != 0);
  CHECK_FALSE(fs::exists("owned-backquote"));
}

TEST_CASE("parameters may be called m, n, k and t: the generated code compiles and runs") {
  // The generated code's own m, n, k (the sizes) and t0, t1, ... (temps)
  // must not collide with a user's names (issue 10).
  std::string text = read(std::string(IDAPBC_TEST_DATA) + "/cached_ball_and_beam.toml");
  const std::string name = "name = \"cached_ball_and_beam\"";
  text.replace(text.find(name), name.size(), "name = \"short_names\"");
  const std::string inputs = "[[inputs]]";
  std::string extra;
  for (const char* n : {"m", "n", "k", "t"})
    extra += "[[parameters]]\nname = \"" + std::string(n) + "\"\nvalue = 2\n\n";
  text.insert(text.find(inputs), extra);
  // They become members of the generated Params struct (beside its gamma,
  // whose size k they once hid) and entries of the runtime's parameter table.
  const fs::path spec_file = scratch() / "short_names.toml";
  std::ofstream(spec_file) << text;
  const Run r = idapbc("simulate " + quote(spec_file.string()) + " --no-plot --out " +
                       quote((scratch() / "short_names").string()));
  INFO(r.out << r.err);
  CHECK(r.status == 0);
}
