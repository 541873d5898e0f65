// docs/spec-format.md against the loader and the command line: its complete
// example is the reference spec byte for byte, its error example is what
// `idapbc check` prints, and every key its tables document is one the loader
// accepts in that section.
#include <catch2/catch.hpp>

#include <regex>
#include <set>

#include "spec/spec_loader.hpp"
#include "test_cli_run.hpp"

using namespace cli_test;

namespace {

const std::string kDoc = std::string(IDAPBC_SOURCE_DIR) + "/docs/spec-format.md";

/// The body of the first fenced block opened by "```<language>".
std::string fenced_block(const std::string& doc, const std::string& language) {
  const std::string open = "```" + language + "\n";
  const auto begin = doc.find(open);
  REQUIRE(begin != std::string::npos);
  const auto end = doc.find("\n```", begin + open.size());
  REQUIRE(end != std::string::npos);
  return doc.substr(begin + open.size(), end + 1 - begin - open.size());
}

/// The 4-space-indented block right after the paragraph starting with `intro`.
std::string indented_block_after(const std::string& doc, const std::string& intro) {
  const auto at = doc.find(intro);
  REQUIRE(at != std::string::npos);
  auto line_begin = doc.find("\n\n", at) + 2;
  std::string block;
  while (line_begin < doc.size() && doc.compare(line_begin, 4, "    ") == 0) {
    const auto end = doc.find('\n', line_begin);
    block += doc.substr(line_begin + 4, end - line_begin - 4) + "\n";
    line_begin = end + 1;
  }
  return block;
}

/// Documented keys: for each TOML table header of a "## " heading ("" for
/// "## Top level"), the backticked first column of its table.
std::vector<std::pair<std::string, std::string>> documented_keys(const std::string& doc) {
  std::vector<std::pair<std::string, std::string>> keys;
  std::vector<std::string> tables;
  const std::regex header(R"(\[\[?[a-z]+\]\]?)");
  for (const std::string& line : lines_of(doc)) {
    if (starts_with(line, "## ")) {
      tables.clear();
      if (line == "## Top level") tables.push_back("");
      for (std::sregex_iterator it(line.begin(), line.end(), header), end; it != end; ++it)
        tables.push_back(it->str());
      continue;
    }
    if (!starts_with(line, "| `")) continue;
    const std::string key = line.substr(3, line.find('`', 3) - 3);
    for (const std::string& t : tables) keys.emplace_back(t, key);
  }
  return keys;
}

/// The reference spec with `key = true` inserted into the first table with
/// header `table` ("" for the top level), or "" when that table already has
/// the key (then the reference itself shows the key is accepted).
std::string with_key(const std::string& reference, const std::string& table,
                     const std::string& key) {
  const std::vector<std::string> lines = lines_of(reference);
  std::size_t begin = 0;
  if (!table.empty()) {
    while (begin < lines.size() && lines[begin] != table) ++begin;
    REQUIRE(begin < lines.size());
    ++begin;
  }
  std::size_t end = begin;
  while (end < lines.size() && !starts_with(lines[end], "[")) ++end;
  const std::regex assignment("^" + key + R"(\s*=)");
  for (std::size_t i = begin; i < end; ++i)
    if (std::regex_search(lines[i], assignment)) return {};
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i == begin) text += key + " = true\n";
    text += lines[i] + "\n";
  }
  return text;
}

}  // namespace

TEST_CASE("the complete example is the reference spec", "[docs]") {
  INFO("docs/spec-format.md must show systems/ball_and_beam.toml as it is: copy it in");
  CHECK(fenced_block(read_file(kDoc), "toml") == read_file(reference_spec_path()));
}

TEST_CASE("the error example is what check prints", "[docs]") {
  const std::string doc = read_file(kDoc);
  const std::string expected = indented_block_after(doc, "For example (the reference spec");
  REQUIRE_FALSE(expected.empty());
  const ScratchDir dir;
  fs::create_directory(dir / "systems");
  std::string text = read_file(reference_spec_path());
  const std::string from = R"~(V = "g*q1*sin(q2)")~";
  text.replace(text.find(from), from.size(), R"~(V = "g*q1*sin(qq2)")~");
  write_file(dir / "systems/ball_and_beam.toml", text);
  const Run r = run_idapbc({"check", "systems/ball_and_beam.toml"}, dir.path());
  CHECK(r.exit_code == 2);
  CHECK(r.err == expected);
}

TEST_CASE("every documented key is one the loader accepts there", "[docs]") {
  const std::string reference = read_file(reference_spec_path());
  const auto keys = documented_keys(read_file(kDoc));
  std::set<std::string> tables;
  for (const auto& [table, key] : keys) tables.insert(table);
  // Every table of the format has its own list.
  CHECK(tables == std::set<std::string>{"", "[[coordinates]]", "[[parameters]]", "[[gains]]",
                                        "[[inputs]]", "[model]", "[design]", "[uncertainty]",
                                        "[[scenarios]]"});
  CHECK(keys.size() > 40);
  int inserted = 0;
  for (const auto& [table, key] : keys) {
    INFO(table << " " << key);
    const std::string text = with_key(reference, table, key);
    if (text.empty()) continue;  // the reference has it, and the reference loads
    ++inserted;
    try {
      idapbc::load_spec_text(text, "t.toml");
    } catch (const idapbc::InputError& e) {
      CHECK(e.message().find("unknown key") == std::string::npos);
      CHECK(e.message().find("unknown top-level key") == std::string::npos);
    }
  }
  // Keys the reference does not use were really tried (q_dot0, gain units, ...).
  CHECK(inserted >= 3);
}
