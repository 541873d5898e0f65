// Breaking generated text at spaces so that no line passes 100 columns.
#pragma once

#include <cstddef>
#include <string>

namespace idapbc {

/// `text` broken at spaces so that the first line, starting at column
/// `first_column`, and every further line, starting with `continuation`,
/// fit in `width` columns, with `tail` more characters after the last one.
/// Further lines begin with a newline and `continuation`. A word longer than
/// a line stays whole (code must not be cut inside a token).
std::string wrap_at_spaces(const std::string& text, std::size_t first_column,
                           const std::string& continuation, std::size_t tail = 0,
                           std::size_t width = 100);

}  // namespace idapbc
