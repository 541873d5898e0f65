// The fuzzers' inputs in the normal test suite: every seed of tests/fuzz/corpus,
// every past finding of tests/fuzz/regressions (an input that crashed, hung
// or leaked in a harness, kept byte for byte) and every bad spec, through
// the harnesses' own functions (tests/fuzz/fuzz_targets.hpp). In a plain build
// this catches a finding coming back as a crash or an escaping exception; in
// the sanitizer build (scripts/sanitize.sh) also as a memory error.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/fuzz_targets.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = IDAPBC_SOURCE_DIR;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The regular files of `dir` (not recursive), sorted; none when it is absent.
std::vector<fs::path> files_of(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file() && entry.path().filename() != "README.md")
        files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("spec harness: seeds, past findings and bad specs end in a load or an InputError") {
  int seeds = 0;
  for (const fs::path& dir :
       {kSource / "tests/fuzz/corpus/spec", kSource / "tests/fuzz/regressions/spec"})
    for (const fs::path& file : files_of(dir)) {
      INFO(file.string());
      CHECK_NOTHROW(idapbc::fuzz::load_spec_input(read_bytes(file)));
      ++seeds;
    }
  CHECK(seeds >= 20);
  int bad = 0;
  for (const fs::path& file : files_of(kSource / "tests/data/bad")) {
    INFO(file.string());
    CHECK_FALSE(idapbc::fuzz::load_spec_input(read_bytes(file)));
    ++bad;
  }
  CHECK(bad >= 10);
  for (const fs::path& file : files_of(kSource / "systems")) {
    INFO(file.string());
    CHECK(idapbc::fuzz::load_spec_input(read_bytes(file)));
  }
}

TEST_CASE("expression harness: seeds and past findings parse or end in an ExpressionError") {
  int seeds = 0;
  for (const fs::path& dir :
       {kSource / "tests/fuzz/corpus/expression", kSource / "tests/fuzz/regressions/expression"})
    for (const fs::path& file : files_of(dir)) {
      INFO(file.string());
      CHECK_NOTHROW(idapbc::fuzz::parse_expression_input(read_bytes(file)));
      ++seeds;
    }
  CHECK(seeds >= 100);
  // The harness tells the two outcomes apart (a harness that refused
  // everything would pass the loop above).
  CHECK(idapbc::fuzz::parse_expression_input("q1^2 + sin(q2)*L"));
  CHECK_FALSE(idapbc::fuzz::parse_expression_input("q1^^2"));
  CHECK(idapbc::fuzz::parse_expression_input("1/(q1 - 1)"));  // a pole at the point: no throw
}
