#include "spec/toml_guard.hpp"

#include <fmt/format.h>

#include <vector>

namespace idapbc {
namespace {

/// Decodes the UTF-8 sequence at `i`: its code point and length, or length 0
/// when the bytes there are not valid UTF-8 (overlong forms, surrogates and
/// values above U+10FFFF included).
struct CodePoint {
  char32_t value = 0;
  std::size_t length = 0;
};

CodePoint decode(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return {b0, 1};
  std::size_t length = 0;
  char32_t value = 0, min = 0;
  if ((b0 & 0xE0) == 0xC0) length = 2, value = b0 & 0x1F, min = 0x80;
  else if ((b0 & 0xF0) == 0xE0) length = 3, value = b0 & 0x0F, min = 0x800;
  else if ((b0 & 0xF8) == 0xF0) length = 4, value = b0 & 0x07, min = 0x10000;
  else return {};
  if (i + length > s.size()) return {};
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {};
    value = (value << 6) | (byte(i + k) & 0x3F);
  }
  if (value < min || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return {};
  return {value, length};
}

std::size_t run_of(std::string_view s, std::size_t i, char c) {
  std::size_t n = 0;
  while (i + n < s.size() && s[i + n] == c) ++n;
  return n;
}

bool is_blank_or_break(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/// Where toml++ ends a bare value (is_value_terminator in its unicode.h).
bool ends_bare_value(char c) {
  return is_blank_or_break(c) || c == ',' || c == ']' || c == '}' || c == '#';
}

std::string code_point_name(char32_t c) { return fmt::format("U+{:04X}", static_cast<unsigned>(c)); }

}  // namespace

std::optional<TextProblem> toml_text_problem(std::string_view s) {
  enum class State { Outside, Comment, Basic, Literal, MultiBasic, MultiLiteral };
  State state = State::Outside;
  bool bare = false;      // inside a bare key or value
  bool in_value = false;  // after a key's '=' (a '=' there does not end a bare value)
  std::vector<char> nest;  // the open arrays ('[') and inline tables ('{') of a value
  // A UTF-8 byte order mark may start the file (toml++ skips it).
  std::size_t i = s.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  while (i < s.size()) {
    const CodePoint cp = decode(s, i);
    if (cp.length == 0)
      return TextProblem{i, fmt::format("invalid UTF-8 (byte 0x{:02x})",
                                        static_cast<unsigned char>(s[i]))};
    const char c = cp.value < 0x80 ? static_cast<char>(cp.value) : '\0';
    switch (state) {
      case State::Outside:
        if (cp.value >= 0x80)
          return TextProblem{i, "non-ASCII character " + code_point_name(cp.value) +
                                    " outside a string or comment"};
        if (c == '\n') in_value = !nest.empty() && nest.back() == '[';  // arrays span lines
        if (bare) {
          // Inside a bare key or value toml++ reads on to the value's end,
          // asking of each character whether it is whitespace, so a quote
          // there starts no string (found by tests/fuzz: `x =9"` and
          // `nm=0'\x7f['` followed by non-ASCII). A key also ends at '='.
          if (!ends_bare_value(c) && (in_value || c != '=')) break;
          bare = false;
        }
        if (c == '#') {
          state = State::Comment;
        } else if (c == '"' || c == '\'') {
          const bool multi = run_of(s, i, c) >= 3;
          state = c == '"' ? (multi ? State::MultiBasic : State::Basic)
                           : (multi ? State::MultiLiteral : State::Literal);
          i += multi ? 3 : 1;
          continue;
        } else if (c == '=') {
          in_value = true;
        } else if (c == '{') {  // an inline table's keys
          nest.push_back('{');
          in_value = false;
        } else if (c == '[') {
          if (in_value) nest.push_back('[');  // an array (not a table header)
        } else if (c == ']' || c == '}') {
          if (!nest.empty()) nest.pop_back();
          if (c == '}') in_value = true;
        } else if (c == ',') {
          in_value = nest.empty() || nest.back() == '[';
        } else if (!is_blank_or_break(c) && c != '.') {  // '.' joins the parts of a dotted key
          bare = true;
        }
        break;
      case State::Comment:
        if (c == '\n') state = State::Outside, in_value = !nest.empty() && nest.back() == '[';
        break;
      case State::Basic:
        if (c == '\\' && i + 1 < s.size() && s[i + 1] != '\n') {
          i += 1 + decode(s, i + 1).length;  // an escaped quote does not end the string
          continue;
        }
        if (c == '"' || c == '\n') state = State::Outside;
        break;
      case State::Literal:
        if (c == '\'' || c == '\n') state = State::Outside;
        break;
      case State::MultiBasic:
        if (c == '\\' && i + 1 < s.size()) {
          const CodePoint next = decode(s, i + 1);
          if (next.value >= 0x80)
            return TextProblem{i + 1, "invalid escape: a backslash followed by " +
                                          code_point_name(next.value)};
          if (next.length > 0 && is_blank_or_break(s[i + 1])) {
            // A line-ending backslash: toml++ skips the blanks and line breaks
            // that follow and asks whether the next character is whitespace.
            std::size_t j = i + 1;
            while (j < s.size() && is_blank_or_break(s[j])) ++j;
            if (j < s.size() && static_cast<unsigned char>(s[j]) >= 0x80)
              return TextProblem{j, "a non-ASCII character cannot start a line continued by "
                                    "a line-ending backslash (toml++ 3.3 mishandles it); put "
                                    "an ASCII character before it"};
            i = j;
            continue;
          }
          i += 1 + (next.length > 0 ? next.length : 0);
          continue;
        }
        if (c == '"' && run_of(s, i, '"') >= 3) {
          i += run_of(s, i, '"');  // up to two quotes before the closing ones are content
          state = State::Outside;
          continue;
        }
        break;
      case State::MultiLiteral:
        if (c == '\'' && run_of(s, i, '\'') >= 3) {
          i += run_of(s, i, '\'');
          state = State::Outside;
          continue;
        }
        break;
    }
    i += cp.length;
  }
  return std::nullopt;
}

}  // namespace idapbc
