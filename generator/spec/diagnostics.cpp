#include "spec/diagnostics.hpp"

#include <algorithm>
#include <vector>

namespace idapbc {

std::string format_diagnostic(const SourceLoc& loc, const std::string& message,
                              const std::string& source_line) {
  std::string out = loc.file.empty() ? std::string("<input>") : loc.file;
  if (loc.line > 0) {
    out += ":" + std::to_string(loc.line);
    if (loc.column > 0) out += ":" + std::to_string(loc.column);
  }
  out += ": error: " + message;
  if (!source_line.empty()) {
    out += "\n    " + source_line;
    if (loc.column > 0) {
      // Keep tabs so the caret lines up under the same glyphs.
      std::string pad;
      for (int i = 0; i + 1 < loc.column && i < static_cast<int>(source_line.size()); ++i)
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
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace idapbc
