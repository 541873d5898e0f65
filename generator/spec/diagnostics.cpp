#include "spec/diagnostics.hpp"

#include <algorithm>
#include <vector>

namespace idapbc {

namespace {

bool is_continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

std::string format_diagnostic(const SourceLoc& loc, const std::string& message,
                              const std::string& whole_line) {
  // A long line (a 60 KB expression) is shown as the part around the column.
  constexpr std::size_t kWidth = 160;
  std::string source_line = whole_line;
  int column = loc.column;
  if (whole_line.size() > kWidth) {
    const std::size_t at = loc.column > 0 ? static_cast<std::size_t>(loc.column - 1) : 0;
    std::size_t begin = std::min(at > kWidth / 2 ? at - kWidth / 2 : 0, whole_line.size());
    std::size_t end = std::min(whole_line.size(), begin + kWidth);
    while (begin > 0 && is_continuation_byte(whole_line[begin])) --begin;  // whole UTF-8 characters
    while (end < whole_line.size() && is_continuation_byte(whole_line[end])) ++end;
    source_line = (begin > 0 ? "..." : "") + whole_line.substr(begin, end - begin) +
                  (end < whole_line.size() ? "..." : "");
    if (column > 0) column = column - static_cast<int>(begin) + (begin > 0 ? 3 : 0);
  }
  std::string out = loc.file.empty() ? std::string("<input>") : loc.file;
  if (loc.line > 0) {
    out += ":" + std::to_string(loc.line);
    if (loc.column > 0) out += ":" + std::to_string(loc.column);
  }
  out += ": error: " + message;
  if (!source_line.empty()) {
    out += "\n    " + source_line;
    if (column > 0) {
      // Keep tabs so the caret lines up under the same glyphs.
      std::string pad;
      for (int i = 0; i + 1 < column && i < static_cast<int>(source_line.size()); ++i)
        pad += source_line[i] == '\t' ? '\t' : ' ';
      out += "\n    " + pad + "^";
    }
  }
  return out;
}

InputError::InputError(const SourceLoc& loc, const std::string& message,
                       const std::string& source_line)
    : std::runtime_error(format_diagnostic(loc, message, source_line)),
      loc_(loc),
      message_(message) {}

int edit_distance(const std::string& a, const std::string& b) {
  // Optimal string alignment: insertions, deletions, substitutions and
  // transpositions of neighbours each cost 1, so 'sni' is 1 from 'sin' and
  // 2 from 'sec' (plain Levenshtein ties them).
  std::vector<std::vector<int>> d(a.size() + 1, std::vector<int>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1,
                          d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace idapbc
