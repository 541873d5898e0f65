#include "spec/toml_access.hpp"

#include <algorithm>

#include "spec/free_text.hpp"
#include "spec/suggestion.hpp"

namespace idapbc {

SourceLoc loc_of(const Spec& spec, const toml::node& node) {
  const auto& begin = node.source().begin;
  return {spec.path, static_cast<int>(begin.line), static_cast<int>(begin.column)};
}

SourceLoc char_loc(const Spec& spec, const toml::node& node, std::size_t offset) {
  SourceLoc loc = loc_of(spec, node);
  const auto* value = node.as_string();
  if (!value || loc.column < 1) return loc;
  const std::string line = spec.line_text(loc.line);
  const std::string& text = value->get();
  const auto quote_at = static_cast<std::size_t>(loc.column - 1);
  if (quote_at + text.size() + 2 > line.size()) return loc;
  const char quote = line[quote_at];
  const bool verbatim = (quote == '"' || quote == '\'') &&
                        line.compare(quote_at + 1, text.size(), text) == 0 &&
                        line[quote_at + 1 + text.size()] == quote;
  // An empty string next to a third quote is the start of a multi-line one.
  if (verbatim && !(text.empty() && quote_at + 2 < line.size() && line[quote_at + 2] == quote))
    loc.column += 1 + static_cast<int>(offset);
  return loc;
}

const std::string& expect_string(const Spec& spec, const toml::node& node,
                                 std::string_view what) {
  if (const auto* s = node.as_string()) return s->get();
  spec.fail(loc_of(spec, node), "'" + std::string(what) + "' must be a string");
}

const toml::array& expect_array(const Spec& spec, const toml::node& node, std::string_view what,
                                std::string_view shape) {
  if (const auto* a = node.as_array()) return *a;
  spec.fail(loc_of(spec, node), "'" + std::string(what) + "' must be " + std::string(shape));
}

std::vector<std::string> expect_strings(const Spec& spec, const toml::node& node,
                                        std::string_view what) {
  const std::string shape = "an array of strings";
  std::vector<std::string> out;
  for (const auto& item : expect_array(spec, node, what, shape)) {
    if (!item.is_string())
      spec.fail(loc_of(spec, item), "'" + std::string(what) + "' must be " + shape);
    out.push_back(item.as_string()->get());
  }
  return out;
}

void check_free_text(const Spec& spec, const toml::node& node, std::string_view what) {
  const std::string& text = expect_string(spec, node, what);
  if (const auto problem = free_text_problem(text))
    spec.fail(char_loc(spec, node, problem->offset), "'" + std::string(what) + "' " + problem->what);
}

TableReader::TableReader(const Spec& spec, const toml::table& table, std::string title,
                         std::vector<std::string> keys)
    : spec_(spec), table_(table), title_(std::move(title)) {
  for (const auto& [key, value] : table_) {
    if (std::find(keys.begin(), keys.end(), key.str()) != keys.end()) continue;
    const auto& begin = key.source().begin;
    const SourceLoc at{spec_.path, static_cast<int>(begin.line), static_cast<int>(begin.column)};
    const std::string where = title_.empty() ? "unknown top-level key '" + std::string(key.str()) + "'"
                                             : "unknown key '" + std::string(key.str()) + "' in " + title_;
    spec_.fail(at, where + did_you_mean(key.str(), keys));
  }
}

const toml::node* TableReader::find(std::string_view key) const { return table_.get(key); }

const toml::node& TableReader::get(std::string_view key) const {
  if (const auto* node = find(key)) return *node;
  const std::string k = "'" + std::string(key) + "'";
  spec_.fail(loc(), title_.empty() ? "missing top-level key " + k
                                   : "missing " + title_ + " key " + k);
}

std::string TableReader::string(std::string_view key) const {
  return expect_string(spec_, get(key), key);
}

std::string TableReader::text_or(std::string_view key, const std::string& fallback) const {
  const auto* node = find(key);
  if (!node) return fallback;
  check_free_text(spec_, *node, key);
  return node->as_string()->get();
}

bool TableReader::bool_or(std::string_view key, bool fallback) const {
  const auto* node = find(key);
  if (!node) return fallback;
  if (const auto* b = node->as_boolean()) return b->get();
  spec_.fail(loc_of(spec_, *node), "'" + std::string(key) + "' must be true or false");
}

SourceLoc TableReader::loc() const {
  if (title_.empty()) return {spec_.path, 0, 0};
  return loc_of(spec_, table_);
}

}  // namespace idapbc
