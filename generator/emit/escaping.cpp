#include "emit/escaping.hpp"

#include <cstdio>

namespace idapbc {

std::string c_string_literal(const std::string& s) {
  std::string out = "\"";
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '?': out += (i > 0 && s[i - 1] == '?') ? "\\?" : "?"; break;
      default:
        if (byte < 0x20 || byte == 0x7f) {
          // Octal, always three digits: a hex escape would swallow following hex digits.
          char escape[5];
          std::snprintf(escape, sizeof escape, "\\%03o", static_cast<unsigned>(byte));
          out += escape;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string comment_text(const std::string& s) {
  std::string out;
  const auto end_line = [&out] {
    while (!out.empty() && (out.back() == ' ' || out.back() == '\t')) out.pop_back();
    if (!out.empty() && out.back() == '\\') out.replace(out.size() - 1, 1, "(backslash)");
  };
  for (const char c : s) {
    const auto byte = static_cast<unsigned char>(c);
    const char previous = out.empty() ? '\0' : out.back();
    if (c == '\n') {
      end_line();
      out += '\n';
    } else if ((previous == '*' && c == '/') || (previous == '/' && c == '*') ||
               (previous == '?' && c == '?')) {
      out += ' ';
      out += c;
    } else if ((byte < 0x20 && c != '\t') || byte == 0x7f) {
      out += ' ';
    } else {
      out += c;
    }
  }
  end_line();
  return out;
}

}  // namespace idapbc
