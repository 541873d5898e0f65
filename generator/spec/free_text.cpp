#include "spec/free_text.hpp"

namespace idapbc {

std::optional<TextProblem> free_text_problem(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n' || c == '\r')
      return TextProblem{i, "must be a single line (it is copied into C++ comments)"};
    if (c < 0x20 || c == 0x7f)
      return TextProblem{i, "must not contain control characters"};
    if (c == '\\')
      return TextProblem{i, "must not contain a backslash (it is copied into C++ string literals)"};
    if (c == '*' && i + 1 < text.size() && text[i + 1] == '/')
      return TextProblem{i, "must not contain '*/' (it would end a C++ comment)"};
  }
  return std::nullopt;
}

}  // namespace idapbc
