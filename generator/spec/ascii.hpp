// Character classes of the spec language, in ASCII whatever the locale
// (<cctype>'s would follow it, and take int, not char).
#pragma once

namespace idapbc {

constexpr bool is_ascii_digit(char c) { return c >= '0' && c <= '9'; }
constexpr bool is_ascii_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

}  // namespace idapbc
