// `idapbc simulate` with hardware settings, through the real executable: the
// firmware loop's CSV respects the saturation and the rate limit, a seed
// gives one CSV, the summary holds the firmware run and the exact-loop run,
// a scenario's keys are the same settings as --set, settings off change
// nothing, and bad values are refused with exit 2 and one line naming them.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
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
  static const fs::path dir = simulate_run::make_scratch("idapbc_test_simulate_hardware");
  return dir;
}

Run idapbc(const std::string& args) {
  return simulate_run::idapbc_in(scratch(), args, scratch() / "cache");
}

const std::string kBallAndBeam = quote(std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml");

// The realistic settings of docs/hardware.md, with the torque limit of the
// test spec's scenario.
const std::string kHardware =
    "--set rate=1000 --set encoder_counts=4096,4096 --set 'encoder_range=40,2*pi' "
    "--set noise=0.001,0.0001 --set filter_cutoff=20 --set delay_samples=1 --set u_max=150 "
    "--set du_max=1000";

std::string simulate(const std::string& out, const std::string& args) {
  return "simulate " + kBallAndBeam + " --scenario case2 --set t_end=5 --no-plot --out " +
         quote((scratch() / out).string()) + " " + args;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  return cells;
}

// The column `name` of a CSV file.
std::vector<double> column(const fs::path& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  const auto at = std::find(header.begin(), header.end(), name);
  REQUIRE(at != header.end());
  const auto index = static_cast<std::size_t>(at - header.begin());
  std::vector<double> values;
  while (std::getline(in, line)) values.push_back(std::stod(split(line)[index]));
  return values;
}

}  // namespace

TEST_CASE("the firmware loop: limits respected in the CSV, both runs in the summary") {
  const Run r = idapbc(simulate("limits", kHardware));
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  const fs::path dir = scratch() / "limits";
  CHECK_THAT(r.out, Catch::Contains("case2 hardware: 1000 Hz; encoders q1 4096 counts over 40 m") &&
                        Catch::Contains("|u| <= 150 N m; |du/dt| <= 1000 N m/s") &&
                        Catch::Contains("case2 adaptive (paper law), firmware loop: ok") &&
                        Catch::Contains("case2 adaptive (paper law), exact loop: ok") &&
                        Catch::Contains("case2 standard, exact loop: ok"));
  for (const char* file : {"adaptive.csv", "standard.csv"}) {
    INFO(file);
    const std::vector<double> u = column(dir / file, "u");
    double peak = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
      peak = std::max(peak, std::abs(u[i]));
      // Rows are 0.01 s apart: at most 1000 N m/s * 0.01 s between them.
      if (i > 0) CHECK(std::abs(u[i] - u[i - 1]) <= 10 + 1e-9);
    }
    CHECK(peak <= 150);
    CHECK(column(dir / file, "u_cmd").size() == u.size());  // the firmware columns are there
  }
  // The standard controller asks for more than it gets (its exact loop: 312 N m).
  double command_peak = 0;
  for (double c : column(dir / "standard.csv", "u_cmd")) command_peak = std::max(command_peak, std::abs(c));
  CHECK(command_peak > 150);
  const std::string exact_header = read(dir / "adaptive.exact.csv").substr(0, 200);
  CHECK(exact_header.find("u_cmd") == std::string::npos);  // the exact loop's CSV is today's

  const nlohmann::json s = nlohmann::json::parse(read(dir / "summary.json"));
  CHECK(s["hardware"]["rate"] == 1000.0);
  CHECK(s["hardware"]["u_max"]["u"] == 150.0);
  CHECK(s["hardware"]["encoder_range"]["q2"] == Approx(2 * 3.14159265358979323846));
  CHECK(s["hardware"]["firmware_loop"] == true);
  CHECK(s["integration"]["rate_hz"] == 1000.0);
  for (const char* c : {"adaptive", "standard"}) {
    INFO(c);
    const nlohmann::json& run = s["controllers"][c];
    CHECK(run["csv"] == std::string(c) + ".csv");
    CHECK(run["exact_loop"]["csv"] == std::string(c) + ".exact.csv");
    CHECK(run["inputs"]["u"]["peak_abs"].get<double>() <= 150);
    CHECK(run["exact_loop"]["inputs"]["u"]["peak_abs"].get<double>() > 120);  // unlimited
    CHECK(run["exact_loop"]["status"] == "ok");
  }
}

TEST_CASE("the noise is seeded: same seed, same CSV; another seed, another CSV") {
  const std::string noisy =
      "--controller adaptive --set rate=1000 --set noise=0.001,0.0001 --set filter_cutoff=20 ";
  REQUIRE(idapbc(simulate("seed1a", noisy + "--set noise_seed=11")).status == 0);
  REQUIRE(idapbc(simulate("seed1b", noisy + "--set noise_seed=11")).status == 0);
  REQUIRE(idapbc(simulate("seed2", noisy + "--set noise_seed=12")).status == 0);
  const std::string a = read(scratch() / "seed1a/adaptive.csv");
  CHECK(a.size() > 10000);
  CHECK(a == read(scratch() / "seed1b/adaptive.csv"));
  CHECK(a != read(scratch() / "seed2/adaptive.csv"));
  // The exact loop has no noise at all.
  CHECK(read(scratch() / "seed1a/adaptive.exact.csv") == read(scratch() / "seed2/adaptive.exact.csv"));
}

TEST_CASE("settings off change nothing: --set rate is --rate, byte for byte") {
  REQUIRE(idapbc(simulate("rate_option", "--rate 1000")).status == 0);
  const Run keyed = idapbc(simulate("rate_set", "--set rate=1000"));
  REQUIRE(keyed.status == 0);
  for (const char* file : {"adaptive.csv", "standard.csv"})
    CHECK(read(scratch() / "rate_option" / file) == read(scratch() / "rate_set" / file));
  CHECK_FALSE(fs::exists(scratch() / "rate_set/adaptive.exact.csv"));  // no firmware loop, no exact run
  CHECK(keyed.out.find("firmware") == std::string::npos);
  const nlohmann::json plain = nlohmann::json::parse(read(scratch() / "rate_option/summary.json"));
  CHECK_FALSE(plain.contains("hardware"));
  CHECK_FALSE(plain["controllers"]["adaptive"].contains("exact_loop"));
}

TEST_CASE("a scenario's hardware keys are the same settings as --set") {
  const std::string data = std::string(IDAPBC_TEST_DATA);
  const Run keys = idapbc("simulate " + quote(data + "/hardware_ball_and_beam.toml") +
                          " --no-plot --out " + quote((scratch() / "keys").string()));
  INFO(keys.out << keys.err);
  REQUIRE(keys.status == 0);
  CHECK_THAT(keys.out, Catch::Contains("brief hardware: 1000 Hz") &&
                           Catch::Contains("delay 1 sample;"));
  // The same numbers by --set on the same mathematics under the other name.
  const Run set = idapbc("simulate " + quote(data + "/cached_ball_and_beam.toml") + " --no-plot --out " +
                         quote((scratch() / "set").string()) + " " + kHardware + " --set noise_seed=3");
  INFO(set.out << set.err);
  REQUIRE(set.status == 0);
  for (const char* file : {"adaptive.csv", "standard.csv", "adaptive.exact.csv"})
    CHECK(read(scratch() / "keys" / file) == read(scratch() / "set" / file));
  // --set overrides a scenario's key.
  const Run over = idapbc("simulate " + quote(data + "/hardware_ball_and_beam.toml") +
                          " --no-plot --controller standard --set u_max=50 --out " +
                          quote((scratch() / "over").string()));
  REQUIRE(over.status == 0);
  double peak = 0;
  for (double u : column(scratch() / "over/standard.csv", "u")) peak = std::max(peak, std::abs(u));
  CHECK(peak == Approx(50));
}

TEST_CASE("bad hardware settings: exit 2, one line naming the setting, nothing written") {
  const fs::path dir = scratch() / "bad";
  const std::string base = "simulate " + kBallAndBeam + " --scenario case1 --no-plot --out " +
                           quote(dir.string()) + " ";
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"--set rate=1000 --set u_max=-20", "--set 'u_max=-20': u_max must be > 0, got -20"},
           {"--set rate=1000 --set u_max=20,20", "u_max expects 1 value, got 2"},
           {"--set rate=1000 --set filter_cutoff=600",
            "filter_cutoff = 600 Hz must be below the Nyquist frequency 500 Hz of the sample rate 1000 Hz"},
           {"--rate 100 --set filter_cutoff=50", "filter_cutoff = 50 Hz must be below the Nyquist"},
           {"--set rate=1000 --set encoder_counts=0,4096 --set encoder_range=40,6.3",
            "encoder_counts must be a whole number of counts from 1 to 2^40, got 0"},
           {"--set rate=1000 --set encoder_counts=4096,4096", "encoder_counts needs encoder_range"},
           {"--set du_max=100", "need a sample rate: give rate or --rate"},
           {"--set rate=0", "rate must be > 0, got 0"},
           {"--set rate=1000 --set delay_samples=1.5", "delay_samples must be a whole number"},
           {"--set rate=1000 --set noise=0.1,-1", "noise must be >= 0, got -1"},
           {"--rate 1000 --set rate=500", "--rate and --set 'rate=500' both give the sample rate"},
           {"--set rate=1000 --set u_maks=20", "unknown name 'u_maks' (did you mean 'u_max'?)"},
       }) {
    INFO(c.args);
    const Run r = idapbc(base + c.args);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    CHECK(r.err.find('\n') == r.err.size() - 1);
    CHECK_FALSE(fs::exists(dir));
  }
  // A bad key in a spec is reported where it is.
  std::string text = read(std::string(IDAPBC_TEST_DATA) + "/hardware_ball_and_beam.toml");
  const std::string from = "u_max = [150]";
  text.replace(text.find(from), from.size(), "u_max = [-150]");
  std::ofstream(scratch() / "bad_key.toml") << text;
  const Run r = idapbc("simulate " + quote((scratch() / "bad_key.toml").string()) + " --no-plot --out " +
                       quote(dir.string()));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("bad_key.toml:") &&
                        Catch::Contains("error: u_max must be > 0, got -150"));
  CHECK_FALSE(fs::exists(dir));
}
