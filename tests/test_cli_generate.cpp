// `idapbc generate` end to end, for what the generated text must survive:
// the longest name a spec may have, and free text that a C or C++ compiler
// would read as a trigraph in a comment.
#include <catch2/catch.hpp>

#include "test_cli_run.hpp"

using namespace cli_test;

namespace {

/// The reference spec with each `from` (which must occur) replaced by `to`.
std::string edited(std::vector<std::pair<std::string, std::string>> edits) {
  std::string text = read_file(reference_spec_path());
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  return text;
}

/// Compiles `source` (syntax only) with the generated folder and runtime/ on
/// the include path and `flags`; the exit code.
int compile(const fs::path& source, const std::string& flags) {
  const std::string command = std::string(IDAPBC_CXX) + " -std=c++17 -fsyntax-only " + flags +
                              " -I" + IDAPBC_EIGEN_DIR + " -I" + IDAPBC_SOURCE_DIR + "/runtime -I" +
                              source.parent_path().string() + " " + source.string() + " 2>&1";
  return std::system(command.c_str());
}

}  // namespace

TEST_CASE("a system name at the 64-character limit generates its files", "[cli][generate]") {
  const ScratchDir dir;
  const std::string name(64, 'b');
  write_file(dir / "spec.toml", edited({{"name = \"ball_and_beam\"", "name = \"" + name + "\""}}));
  const Run r = run_idapbc({"generate", (dir / "spec.toml").string(), "-o", (dir / "out").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::file_size(dir / "out" / (name + "_system.cpp")) > 1000);
}

TEST_CASE("a long name, title and file name still give lines of at most 100 columns",
          "[cli][generate]") {
  const ScratchDir dir;
  const std::string name(64, 'b');
  const std::string title = "Ball and beam, " + std::string(40, 'x') +
                            " with a title that goes on and on and on and on and on and on";
  const fs::path spec = dir / (std::string(70, 's') + ".toml");
  write_file(spec, edited({{"name = \"ball_and_beam\"", "name = \"" + name + "\""},
                           {"title = \"Ball and beam\"", "title = \"" + title + "\""}}));
  for (const char* target : {"cpp", "c"}) {
    const fs::path out = dir / target;
    const Run r = run_idapbc({"generate", spec.string(), "-o", out.string(), "--target", target});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    for (const auto& entry : fs::directory_iterator(out)) {
      std::size_t longest = 0;
      for (const std::string& line : lines_of(read_file(entry.path())))
        longest = std::max(longest, line.size());
      INFO(entry.path());
      CHECK(longest <= 100);
    }
  }
}

TEST_CASE("titles ending in ?\?/ are not trigraphs in the generated comments", "[cli][generate]") {
  // "?\?/" without the backslash is the trigraph of a backslash: at the end of a // comment it
  // spliced the next line into the comment (-trigraphs), and -Wtrigraphs
  // flagged it. Free text may not contain a backslash, but it may contain this.
  const ScratchDir dir;
  write_file(dir / "spec.toml",
             edited({{"title = \"Ball and beam\"", "title = \"Ball and beam ?\?/\""},
                     {"title = \"Paper case 1: q(0) = (0, 91.7 deg), kv = 20, L = 0.5\"",
                      "title = \"case 1 ?\?/\""},
                     {"label = \"ball position\"", "label = \"ball ?\?/\""}}));
  const fs::path out = dir / "out";
  const Run r = run_idapbc({"generate", (dir / "spec.toml").string(), "-o", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);

  const std::string system = read_file(out / "ball_and_beam_system.cpp");
  CHECK_THAT(system, Catch::Contains("// Scenario \"case1\": case 1 ? ?/\n"));
  CHECK_THAT(system, Catch::Contains("// Ball and beam ? ?/: self-description"));
  for (const std::string file : {"ball_and_beam_system.cpp", "ball_and_beam_controller.hpp",
                                  "ball_and_beam_plant.hpp", "ball_and_beam_jacobian.hpp"}) {
    INFO(file);
    // String literals keep the title, escaped as ?\?/; comments have "? ?/".
    for (const std::string& line : lines_of(read_file(out / file)))
      if (line.find("//") != std::string::npos) CHECK(line.find("?\?") == std::string::npos);
  }
  const fs::path source = out / "ball_and_beam_system.cpp";
  CHECK(compile(source, "-Wall -Werror -Werror=trigraphs") == 0);
  CHECK(compile(source, "-trigraphs -Wall -Werror") == 0);
}

TEST_CASE("sign() in Phi generates code that compiles: its derivative is 0 in the Jacobian",
          "[cli][generate][sign]") {
  // The stiff integrators' Jacobian differentiates Phi by q_dot; GiNaC leaves
  // D[0](csgn), which has no code, and generate stopped with an internal error.
  const ScratchDir dir;
  const Run r = run_idapbc({"generate", std::string(IDAPBC_TEST_DATA) + "/spec_language.toml",
                            "-o", (dir / "out").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const auto& entry : fs::directory_iterator(dir / "out")) {
    INFO(entry.path());
    CHECK_THAT(read_file(entry.path()), !Catch::Contains("csgn"));
  }
  // The system source includes the controller, plant and Jacobian headers.
  CHECK(compile(dir / "out" / "ball_and_beam_defs_system.cpp", "-Wall -Wextra -Werror") == 0);
}
