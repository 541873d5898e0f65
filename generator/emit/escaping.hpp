// The one place where text is escaped for generated C/C++ source.
#pragma once

#include <string>

namespace idapbc {

/// `s` as a C/C++ string literal, quotes included: `"` -> `\"`, `\` -> `\\`,
/// newline -> `\n`, tab -> `\t`, carriage return -> `\r`, other control
/// bytes as three-digit octal escapes, and "??" as "?\?" (no trigraphs in C).
/// Bytes >= 0x80 (UTF-8) are kept as they are.
std::string c_string_literal(const std::string& s);

/// `s` made safe as the text of a comment: inside /* ... */ and, line by line,
/// after //. "*/" and "/*" become "* /" and "/ *" (end of comment, -Wcomment),
/// "??" becomes "? ?" (trigraphs), trailing blanks are dropped and a backslash
/// that ends a line becomes "(backslash)" (a line splice would swallow the next
/// line), control bytes other than newline and tab become spaces.
std::string comment_text(const std::string& s);

}  // namespace idapbc
