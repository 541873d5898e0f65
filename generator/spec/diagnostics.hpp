// Errors a user can act on: every bad input is reported as
//   file:line:column: error: what is wrong
//     <the offending line>
//     <caret under the spot>
// and the CLI exits with code 2 without writing anything.
#pragma once

#include <stdexcept>
#include <string>

namespace idapbc {

/// A position in a spec file (1-based line and column; 0 means unknown).
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

/// The one exception type for bad input. `what()` is the full, formatted
/// message (location, text, offending line and caret).
class InputError : public std::runtime_error {
 public:
  /// `source_line` is the text of line `loc.line` (empty when unknown).
  InputError(const SourceLoc& loc, const std::string& message,
             const std::string& source_line = {});

  const SourceLoc& where() const { return loc_; }
  /// The bare message, without location or excerpt.
  const std::string& message() const { return message_; }

 private:
  SourceLoc loc_;
  std::string message_;
};

/// Formats `file:line:col: error: message` plus the excerpt and caret.
std::string format_diagnostic(const SourceLoc& loc, const std::string& message,
                              const std::string& source_line);

/// Optimal string alignment distance (Levenshtein plus transpositions of
/// neighbours), for "did you mean ...?" hints.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace idapbc
