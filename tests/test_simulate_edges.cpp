// `idapbc simulate` probed as a careless user would (issues 13 and 14): odd
// --set values, runs too large to be meant, a damaged or shared cache, a run
// killed halfway, and a terminal that wants progress. Each case checks the
// exit code and the message, through the real executable.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "simulate_run.hpp"

namespace {

namespace fs = std::filesystem;

using simulate_run::quote;
using simulate_run::read;
using simulate_run::Run;

const fs::path& scratch() {
  static const fs::path dir = simulate_run::make_scratch("idapbc_test_edges");
  return dir;
}

// `tag` keeps the captured output of concurrent runs apart.
Run idapbc(const std::string& args, const fs::path& cache = scratch() / "cache",
           const std::string& tag = "run") {
  return simulate_run::idapbc_in(scratch(), args, cache, tag);
}

const std::string kSpec = quote(std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml");
const std::string kCached = quote(std::string(IDAPBC_TEST_DATA) + "/cached_ball_and_beam.toml");

bool one_line(const std::string& err) { return !err.empty() && err.find('\n') == err.size() - 1; }

// The cache entry of the non-shipped spec in `cache` (there is one).
fs::path only_entry(const fs::path& cache) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(cache)) entries.push_back(e.path());
  REQUIRE(entries.size() == 1);
  return entries[0];
}

}  // namespace

TEST_CASE("--set is held to the spec's rules for a scenario's set") {
  const fs::path dir = scratch() / "set";
  const std::string base = "simulate " + kSpec + " --scenario case1 --no-plot --out " + quote(dir.string());
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           // L is declared positive; the spec's own set = { L = -1 } is refused too.
           {"--set L=-1", "idapbc: error: --set 'L=-1': 'L' is declared positive, but --set gives it -1\n"},
           {"--set kv=0x10", "idapbc: error: --set 'kv=0x10': '0x10' is not a number"},
           {"--set kv=inf", "idapbc: error: --set 'kv=inf': 'inf' is not a number"},
           {"--set q0=0,nan", "idapbc: error: --set 'q0=0,nan': 'nan' is not a number"},
           {"--set kv=3 --set kv=5", "idapbc: error: --set 'kv=5': kv is already set by --set 'kv=3'\n"},
           {"--set gamma=1,1,1,1 --set gamma2=3", "gamma2 is already set by --set 'gamma=1,1,1,1'"},
       }) {
    INFO(c.args);
    const Run r = idapbc(base + " " + c.args);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::StartsWith(c.message) || Catch::Contains(c.message));
    CHECK(one_line(r.err));
    CHECK_FALSE(fs::exists(dir));
  }
  // The spec says the same about its own set, at the value.
  std::string text = read(std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml");
  const std::string from = "set = { kp = 1, kv = 20, L = 0.5 }";
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), "set = { kp = 1, kv = 20, L = -1 }");
  const fs::path bad = scratch() / "negative_L.toml";
  std::ofstream(bad) << text;
  const Run spec = idapbc("check " + quote(bad.string()));
  CHECK(spec.status == 2);
  CHECK_THAT(spec.err, Catch::StartsWith(bad.string() + ":104:30: error: 'L' is declared positive, "
                                                        "but 'set' gives it -1"));

  // A subnormal is a number (it was "not a number"), and pi/2 a constant as in a spec.
  const Run tiny = idapbc(base + " --set L=1e-310 --set kv=pi/2 --set t_end=0.1");
  CHECK((tiny.status == 0 || tiny.status == 1));  // it runs; the physics may stop it
  const nlohmann::json summary = nlohmann::json::parse(read(dir / "summary.json"));
  CHECK(summary["prm"]["L"] == 1e-310);
  CHECK(summary["prm"]["kv"] == Approx(1.5707963267948966));

  // Tolerances: a decimal number, finite (inf was accepted and the run diverged).
  const Run atol = idapbc(base + " --atol inf");
  CHECK(atol.status == 2);
  CHECK_THAT(atol.err, Catch::Contains("--atol: 'inf' is not a decimal number"));
}

TEST_CASE("runs too large to be meant are refused with the estimate; --force runs them") {
  const fs::path dir = scratch() / "large";
  const std::string base = "simulate " + kSpec + " --scenario case1 --no-plot --out " + quote(dir.string());
  const Run horizon = idapbc(base + " --set t_end=1e12");  // was std::bad_alloc
  CHECK(horizon.status == 2);
  CHECK(horizon.err ==
        "idapbc: error: this simulation is too large: about 2e+14 output rows (6.8e+10 MB of CSV) "
        "and 0 controller samples, past the limits of 268 MB of CSV and 1e+08 samples; shorten "
        "t_end, lower --rate, or pass --force to run it anyway\n");
  const Run rate = idapbc(base + " --rate 1e9");  // 1e11 samples: ran silently until killed
  CHECK(rate.status == 2);
  CHECK_THAT(rate.err, Catch::Contains("2e+11 controller samples"));
  CHECK_FALSE(fs::exists(dir));
  // Past the limit with --force: 2e8 samples... too slow for a test; a small
  // run shows that --force is accepted and changes nothing else.
  CHECK(idapbc(base + " --force --set t_end=1").status == 0);
}

TEST_CASE("a damaged cached object is rebuilt, saying so, and the next run uses it") {
  const fs::path cache = scratch() / "damaged_cache";
  const std::string run = "simulate " + kCached + " --no-plot --out " + quote((scratch() / "damaged").string());
  REQUIRE(idapbc(run, cache).status == 0);
  const fs::path so = only_entry(cache) / "libcached_ball_and_beam.so";
  const std::string good = read(so);
  REQUIRE(good.size() > 1000);

  // Truncated to half: dlopen died of SIGBUS (exit 135), on every rerun.
  fs::resize_file(so, good.size() / 2);
  const Run truncated = idapbc(run, cache);
  INFO(truncated.err);
  CHECK(truncated.status == 0);
  CHECK_THAT(truncated.err, Catch::Contains("idapbc: note: the cached build " + so.string() +
                                            " is damaged: it has " + std::to_string(good.size() / 2) +
                                            " bytes, " + std::to_string(good.size()) +
                                            " when it was built; rebuilding\n"));
  CHECK_THAT(truncated.err, Catch::Contains("compiling cached_ball_and_beam"));
  const Run after = idapbc(run, cache);
  CHECK(after.status == 0);
  CHECK_THAT(after.err, Catch::Contains("using the cached build"));
  CHECK(after.err.find("is damaged") == std::string::npos);

  // An ELF header followed by garbage: SIGSEGV before.
  std::ofstream(so, std::ios::binary) << good.substr(0, 64) << std::string(good.size() - 64, '\x5a');
  const Run garbage = idapbc(run, cache);
  CHECK(garbage.status == 0);
  CHECK_THAT(garbage.err, Catch::Contains("is damaged: its hash differs from the one recorded when it "
                                          "was built; rebuilding"));
  CHECK(idapbc(run, cache).err.find("using the cached build") != std::string::npos);
}

TEST_CASE("two runs on an empty cache both succeed with one valid object") {
  const fs::path cache = scratch() / "shared_cache";
  const auto command = [&](const std::string& tag) {
    return "IDAPBC_CACHE_DIR=" + quote(cache.string()) + " " + quote(IDAPBC_EXE) + " simulate " +
           kCached + " --no-plot --out " + quote((scratch() / tag).string()) + " > /dev/null 2> " +
           quote((scratch() / (tag + ".err")).string()) + "; echo $? > " +
           quote((scratch() / (tag + ".rc")).string());
  };
  const std::string both = "(" + command("first") + ") & (" + command("second") + ") & wait";
  REQUIRE(std::system(both.c_str()) == 0);
  INFO(read(scratch() / "first.err") << read(scratch() / "second.err"));
  CHECK(read(scratch() / "first.rc") == "0\n");
  CHECK(read(scratch() / "second.rc") == "0\n");
  CHECK(read(scratch() / "first" / "adaptive.csv") == read(scratch() / "second" / "adaptive.csv"));
  const fs::path entry = only_entry(cache);
  CHECK(fs::exists(entry / "libcached_ball_and_beam.so.manifest"));
  for (const auto& e : fs::directory_iterator(entry))  // no temporaries left
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  const Run third = idapbc("simulate " + kCached + " --no-plot --out " + quote((scratch() / "third").string()),
                           cache);
  CHECK(third.status == 0);
  CHECK_THAT(third.err, Catch::Contains("using the cached build"));
}

TEST_CASE("a cache that cannot be created is a one-line error") {
  const fs::path file = scratch() / "not_a_folder";
  std::ofstream(file) << "x";
  const Run r = idapbc("simulate " + kCached + " --no-plot --out " + quote((scratch() / "nocache").string()),
                       file / "cache");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::StartsWith("idapbc: error: cannot create the cache folder " +
                                      (file / "cache").string()) &&
                        Catch::EndsWith(": Not a directory\n"));
  CHECK(one_line(r.err));
  CHECK_FALSE(fs::exists(scratch() / "nocache"));
}

TEST_CASE("a killed run leaves the previous results whole and a temporary the next run removes") {
  const fs::path dir = scratch() / "killed";
  const std::string base = "simulate " + kSpec + " --scenario case1 --no-plot --out " + quote(dir.string());
  REQUIRE(idapbc(base + " --set t_end=2").status == 0);
  const std::string summary = read(dir / "summary.json"), adaptive = read(dir / "adaptive.csv");

  // A long standard-only run into the same folder, killed while it writes.
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    execl(IDAPBC_EXE, IDAPBC_EXE, "simulate", (std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml").c_str(),
          "--scenario", "case1", "--controller", "standard", "--set", "t_end=1e5", "--force",
          "--no-plot", "--out", dir.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path staging = scratch() / (".killed.tmp-" + std::to_string(pid));
  for (int i = 0; i < 100 && !fs::exists(staging / "standard.csv.part"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  REQUIRE(::kill(pid, SIGKILL) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFSIGNALED(status));

  // The folder still holds the previous run, whole: no new CSV beside the old summary.
  CHECK(read(dir / "summary.json") == summary);
  CHECK(read(dir / "adaptive.csv") == adaptive);
  CHECK(fs::file_size(staging / "standard.csv.part") > 0);  // the half-written CSV is elsewhere

  const Run next = idapbc(base + " --set t_end=1");
  CHECK(next.status == 0);
  CHECK_FALSE(fs::exists(staging));
  CHECK(nlohmann::json::parse(read(dir / "summary.json"))["t_end"] == 1);
}

TEST_CASE("a long run shows its progress on a terminal, and only there") {
  if (std::system("command -v script > /dev/null 2>&1") != 0) {
    WARN("util-linux script is not installed: no terminal to test progress on");
    return;
  }
  // 4e6 controller samples: several seconds.
  const std::string args = "simulate " + kSpec + " --scenario case1 --controller standard --rate 2e5 "
                           "--set t_end=20 --no-plot --out " + quote((scratch() / "progress").string());
  const fs::path typescript = scratch() / "typescript";
  const std::string command = "script -qec " +
                              quote(std::string(IDAPBC_EXE) + " " + args + " > /dev/null") + " " +
                              quote(typescript.string()) + " > /dev/null";
  REQUIRE(std::system(command.c_str()) == 0);
  CHECK_THAT(read(typescript), Catch::Contains("case1 standard: t = ") && Catch::Contains(" of 20 s ("));
  // Not a terminal: nothing on stderr.
  const Run piped = idapbc(args);
  CHECK(piped.status == 0);
  CHECK(piped.err.empty());
}
