// `idapbc list`: one line per spec of a directory (name, title, n, m, k,
// description), sorted by name; a spec that does not load is reported and the
// others are still listed.
#include <catch2/catch.hpp>

#include "test_cli_run.hpp"

using namespace cli_test;

TEST_CASE("list shows the shipped systems, sorted, ball and beam among them", "[cli][list]") {
  const Run r = run_idapbc({"list"}, IDAPBC_SOURCE_DIR);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const std::vector<std::string> lines = lines_of(r.out);
  REQUIRE(lines.size() >= 2);
  CHECK(starts_with(lines[0], "name "));
  // One line per systems/*.toml, in order of the name (the first column).
  std::size_t specs = 0;
  for (const auto& e : fs::directory_iterator(fs::path(IDAPBC_SOURCE_DIR) / "systems"))
    specs += e.path().extension() == ".toml";
  CHECK(lines.size() == specs + 1);
  std::vector<std::string> names;
  for (std::size_t i = 1; i < lines.size(); ++i) names.push_back(lines[i].substr(0, lines[i].find(' ')));
  CHECK(std::is_sorted(names.begin(), names.end()));
  // The reference system, with its sizes and description, columns aligned
  // with the header.
  bool found = false;
  for (const std::string& line : lines) {
    if (!starts_with(line, "ball_and_beam ")) continue;
    found = true;
    CHECK(line.find("  Ball and beam  ") != std::string::npos);
    const auto sizes = line.find(" 2 1 4  ");
    REQUIRE(sizes != std::string::npos);
    CHECK(lines[0].find("n m k  description") == sizes + 1);
    CHECK(line.substr(sizes + 8) ==
          "Ball rolling on a torque-driven beam; adaptive IDA-PBC of the seed paper, Section 4");
  }
  CHECK(found);
}

TEST_CASE("list --dir sorts by system name, not by file name", "[cli][list]") {
  const ScratchDir dir;
  const std::string data = IDAPBC_TEST_DATA;
  fs::copy_file(data + "/synthetic_3dof.toml", dir / "a.toml");
  fs::copy_file(data + "/fully_actuated.toml", dir / "b.toml");
  fs::copy_file(reference_spec_path(), dir / "c.toml");
  write_file(dir / "notes.txt", "not a spec\n");
  const Run r = run_idapbc({"list", "--dir", dir.path().string()});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out ==
        "name            title                            n m k  description\n"
        "ball_and_beam   Ball and beam                    2 1 4  Ball rolling on a torque-driven "
        "beam; adaptive IDA-PBC of the seed paper, Section 4\n"
        "fully_actuated  Fully actuated two-link arm      2 2 0  Test system: m = n, no uncertainty\n"
        "synthetic_3dof  Synthetic 3-DOF, 2 inputs, G(q)  3 2 3  Test system: n = 3, m = 2, "
        "q-dependent input matrix\n");
}

TEST_CASE("list reports a spec that does not load and lists the rest", "[cli][list]") {
  const ScratchDir dir;
  fs::copy_file(reference_spec_path(), dir / "ball_and_beam.toml");
  fs::copy_file(std::string(IDAPBC_TEST_DATA) + "/bad/design_key_typo.toml", dir / "typo.toml");
  const Run r = run_idapbc({"list", "--dir", dir.path().string()});
  CHECK(r.exit_code == 2);
  const std::vector<std::string> out = lines_of(r.out);
  REQUIRE(out.size() == 2);
  CHECK(starts_with(out[1], "ball_and_beam "));
  const std::vector<std::string> err = lines_of(r.err);
  REQUIRE(err.size() == 3);
  CHECK(err[0] == (dir / "typo.toml").string() +
                      ":63:1: error: unknown key 'Md' in [design]; did you mean 'M_d'?");
}

TEST_CASE("list of a missing or empty directory", "[cli][list]") {
  const ScratchDir dir;
  const Run missing = run_idapbc({"list", "--dir", (dir / "nope").string()});
  CHECK(missing.exit_code == 2);
  CHECK(missing.out.empty());
  CHECK(missing.err == (dir / "nope").string() + ": error: not a directory\n");
  const Run empty = run_idapbc({"list", "--dir", dir.path().string()});
  CHECK(empty.exit_code == 0);
  CHECK(empty.out.empty());
  CHECK(empty.err == "no system specs (*.toml) in " + dir.path().string() + "\n");
}
