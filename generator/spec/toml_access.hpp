// Reading the TOML tree of a spec with locations: every type error, missing
// key and unknown key becomes an InputError at the offending value. Used by
// the loader only.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

#include "spec/spec.hpp"

namespace idapbc {

/// Where `node` starts in the spec's file.
SourceLoc loc_of(const Spec& spec, const toml::node& node);

/// Where byte `offset` of the string value `node` is in the file: the
/// opening quote's column + 1 + offset, when the string sits on one line
/// exactly as written (no escapes, not multi-line); otherwise the value's
/// own location.
SourceLoc char_loc(const Spec& spec, const toml::node& node, std::size_t offset);

/// `node` as a string; fails with "'<what>' must be a string".
const std::string& expect_string(const Spec& spec, const toml::node& node, std::string_view what);

/// `node` as an array; fails with "'<what>' must be <shape>", where `shape`
/// says what the array holds ("an array of strings").
const toml::array& expect_array(const Spec& spec, const toml::node& node, std::string_view what,
                                std::string_view shape);

/// `node` as a string array; fails with "'<what>' must be an array of strings".
std::vector<std::string> expect_strings(const Spec& spec, const toml::node& node,
                                        std::string_view what);

/// Fails when the string value `node` (free text: labels, titles, ...) cannot
/// be copied into generated comments and literals (see free_text.hpp).
void check_free_text(const Spec& spec, const toml::node& node, std::string_view what);

/// One table of a spec. The constructor rejects keys not in `keys`
/// ("unknown key 'Md' in [design]; did you mean 'M_d'?").
class TableReader {
 public:
  /// `title` names the table in messages: "[design]", "[[coordinates]]", or
  /// "" for the top level.
  TableReader(const Spec& spec, const toml::table& table, std::string title,
              std::vector<std::string> keys);

  /// The value of `key`, or nullptr when absent.
  const toml::node* find(std::string_view key) const;
  /// The value of `key`; fails with "missing [design] key 'M_d'" when absent.
  const toml::node& get(std::string_view key) const;
  /// A required string.
  std::string string(std::string_view key) const;
  /// An optional free-text string (checked with check_free_text).
  std::string text_or(std::string_view key, const std::string& fallback) const;
  /// An optional boolean.
  bool bool_or(std::string_view key, bool fallback) const;

  /// Where the table starts (its header); no line for the top level.
  SourceLoc loc() const;
  const Spec& spec() const { return spec_; }

 private:
  const Spec& spec_;
  const toml::table& table_;
  std::string title_;
};

}  // namespace idapbc
