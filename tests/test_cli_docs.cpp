// docs/spec-format.md against the loader and the command line: its complete
// example is the reference spec byte for byte, its error example is what
// `idapbc check` prints, and every key its tables document is one the loader
// accepts in that section.
#include <catch2/catch.hpp>

#include <map>
#include <regex>
#include <set>
#include <tuple>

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
  const std::regex header(R"(\[\[?[a-z_]+\]\]?)");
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

TEST_CASE("the documented limits of names and spec files are the loader's", "[docs]") {
  const std::string doc = read_file(kDoc);
  std::smatch m;
  REQUIRE(std::regex_search(doc, m, std::regex(R"(- have at most (\d+) characters)")));
  const std::size_t name_limit = std::stoul(m[1]);
  REQUIRE(std::regex_search(doc, m, std::regex(R"(of at most 1 MiB \((\d+)\s+bytes\))")));
  const std::size_t size_limit = std::stoul(m[1]);

  const ScratchDir dir;
  const std::string reference = read_file(reference_spec_path());
  const std::string from = "name = \"ball_and_beam\"";
  const auto named = [&](std::size_t length) {
    std::string text = reference;
    text.replace(text.find(from), from.size(), "name = \"" + std::string(length, 'b') + "\"");
    write_file(dir / "spec.toml", text);
    return run_idapbc({"check", (dir / "spec.toml").string()});
  };
  // A name one past the limit is refused at load time, with file:line:col;
  // one at the limit passes check (and generates: see test_cli_check).
  const Run too_long = named(name_limit + 1);
  CHECK(too_long.exit_code == 2);
  CHECK_THAT(too_long.err, Catch::StartsWith((dir / "spec.toml").string() + ":9:8: error: invalid name") &&
                               Catch::Contains("at most " + std::to_string(name_limit) + " characters"));
  CHECK(named(name_limit).exit_code == 0);

  std::string padded = reference;
  padded.resize(size_limit, '#');  // the reference spec ends with a newline: a comment
  write_file(dir / "big.toml", padded);
  CHECK(run_idapbc({"check", (dir / "big.toml").string()}).exit_code == 0);
  write_file(dir / "big.toml", padded + "#");
  const Run big = run_idapbc({"check", (dir / "big.toml").string()});
  CHECK(big.exit_code == 2);
  CHECK(big.err == (dir / "big.toml").string() + ": error: the spec file has " +
                       std::to_string(size_limit + 1) + " bytes; a spec may have at most " +
                       std::to_string(size_limit) + " (1 MiB)\n");
}

TEST_CASE("every documented key is one the loader accepts there", "[docs]") {
  // The reference spec with the one table it does not use.
  const std::string reference = read_file(reference_spec_path()) +
                                "\n[[design_constants]]\nname = \"a\"\nvalue = 1\n";
  const auto keys = documented_keys(read_file(kDoc));
  std::set<std::string> tables;
  for (const auto& [table, key] : keys) tables.insert(table);
  // Every table of the format has its own list.
  CHECK(tables == std::set<std::string>{"", "[[coordinates]]", "[[parameters]]", "[[gains]]",
                                        "[[design_constants]]",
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

namespace {

/// The rows of the "which names each field may use" table: field ->
/// allowed kinds, in the loader's words ("coordinates", "momenta", ...).
std::map<std::string, std::set<std::string>> documented_symbol_rules(const std::string& doc) {
  const std::vector<std::string> kinds = {"coordinates", "velocities", "accelerations",
                                          "momenta",     "parameters", "gains",
                                          "design_constants"};
  std::map<std::string, std::set<std::string>> rules;
  bool in_table = false;
  for (const std::string& line : lines_of(doc)) {
    if (starts_with(line, "| Field | q | q_dot | q_ddot | p | parameters | gains | design constants |")) {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    if (!starts_with(line, "|")) break;
    if (starts_with(line, "|---")) continue;
    std::vector<std::string> cells;
    std::size_t at = 1;
    for (std::size_t bar; (bar = line.find('|', at)) != std::string::npos; at = bar + 1)
      cells.push_back(line.substr(at, bar - at));
    REQUIRE(cells.size() == 8);
    std::set<std::string> allowed;
    for (std::size_t i = 0; i < kinds.size(); ++i)
      if (cells[i + 1].find("yes") != std::string::npos) allowed.insert(kinds[i]);
    // `model.M`, `model.V`: every backticked field of the first cell.
    for (std::size_t b = cells[0].find('`'); b != std::string::npos; b = cells[0].find('`', b + 1)) {
      const std::size_t e = cells[0].find('`', b + 1);
      rules[cells[0].substr(b + 1, e - b - 1)] = allowed;
      b = e;
    }
  }
  return rules;
}

}  // namespace

TEST_CASE("the table of which names each field may use is the loader's", "[docs]") {
  const auto rules = documented_symbol_rules(read_file(kDoc));
  // Where to put a name into each field of the reference spec: {from, to with
  // X for the name, the field's name in messages}.
  const std::map<std::string, std::tuple<std::string, std::string, std::string>> fields = {
      {"model.M", {"M = [[\"1\", \"0\"],", "M = [[\"1 + X\", \"0\"],", "M"}},
      {"model.V", {"V = \"g*q1*sin(q2)\"", "V = \"g*q1*sin(q2) + X\"", "V"}},
      {"model.G", {"G = [[\"0\"],", "G = [[\"X\"],", "G"}},
      {"design.M_d", {"M_d = [[\"sqrt(2)", "M_d = [[\"X + sqrt(2)", "M_d"}},
      {"design.V_d", {"V_d = \"g*(1", "V_d = \"X + g*(1", "V_d"}},
      {"design.J2", {"J2 = \"solve\"", "J2 = [[\"0\", \"X\"], [\"-(X)\", \"0\"]]", "J2"}},
      {"design.Kv", {"Kv = [[\"kv\"]]", "Kv = [[\"kv + X\"]]", "Kv"}},
      {"design.q_star", {"q_star = [\"0\", \"0\"]", "q_star = [\"X\", \"0\"]", "q_star"}},
      {"uncertainty.Phi", {"Phi = [[\"q1_dot\",", "Phi = [[\"q1_dot + X\",", "Phi"}},
  };
  const std::vector<std::pair<std::string, std::string>> names_by_kind = {
      {"coordinates", "q1"}, {"velocities", "q1_dot"}, {"accelerations", "q1_ddot"},
      {"momenta", "p1"},     {"parameters", "L"},      {"gains", "kv"},
      {"design_constants", "a"}};
  std::set<std::string> documented;
  for (const auto& [field, allowed] : rules) documented.insert(field);
  std::set<std::string> tested;
  for (const auto& [field, where] : fields) tested.insert(field);
  REQUIRE(documented == tested);

  // The reference spec with a design constant 'a' declared (it has none).
  std::string reference = read_file(reference_spec_path());
  reference.replace(reference.find("[[inputs]]"), 0,
                    "[[design_constants]]\nname = \"a\"\nvalue = 1\n\n");
  for (const auto& [field, where] : fields) {
    const auto& [from, to, message_name] = where;
    const std::set<std::string>& allowed = rules.at(field);
    INFO(field);
    // A name of the first kind the page says the field may not use.
    std::string name;
    for (const auto& [kind, n] : names_by_kind)
      if (!allowed.count(kind)) {
        name = n;
        break;
      }
    REQUIRE_FALSE(name.empty());
    std::string text = reference;
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    std::string replacement = to;
    for (std::size_t x; (x = replacement.find('X')) != std::string::npos;) replacement.replace(x, 1, name);
    text.replace(at, from.size(), replacement);
    std::string message;
    try {
      idapbc::load_spec_text(text, "t.toml");
    } catch (const idapbc::InputError& e) {
      message = e.message();
    }
    INFO(message);
    // "<field> may depend on coordinates, parameters and gains only; ..."
    const std::string prefix = message_name + " may depend on ";
    REQUIRE(starts_with(message, prefix));
    std::string list = message.substr(prefix.size(), message.find(" only") - prefix.size());
    for (std::size_t d; (d = list.find("design constants")) != std::string::npos;)
      list.replace(d, 16, "design_constants");
    std::set<std::string> loader;
    const std::regex word("[a-z_]+");
    for (std::sregex_iterator it(list.begin(), list.end(), word), end; it != end; ++it)
      if (it->str() != "and") loader.insert(it->str());
    CHECK(loader == allowed);
  }
}
