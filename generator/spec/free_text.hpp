// Free text of a spec (labels, units, titles, descriptions, claims) is copied
// into C++ comments and string literals of the generated code and into plot
// titles; it must not be able to end a comment or need escaping.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace idapbc {

/// Why a piece of free text is rejected, and the byte where the problem starts.
struct TextProblem {
  std::size_t offset = 0;
  std::string what;  ///< e.g. "must not contain '*/' (it would end a C++ comment)"
};

/// The first problem of `text`: a line break, "*/", a backslash or another
/// control character; nullopt when the text can be copied as is.
std::optional<TextProblem> free_text_problem(std::string_view text);

}  // namespace idapbc
