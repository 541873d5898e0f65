#include "emit/line_wrap.hpp"

namespace idapbc {

std::string wrap_at_spaces(const std::string& text, std::size_t first_column,
                           const std::string& continuation, std::size_t tail, std::size_t width) {
  std::string out;
  std::size_t at = 0, room = width - first_column;
  while (text.size() - at + tail > room) {
    const std::size_t cut = text.rfind(' ', at + room);
    if (cut == std::string::npos || cut <= at) break;  // one long word: leave it
    out += text.substr(at, cut - at) + "\n" + continuation;
    at = cut + 1;
    room = width - continuation.size();
  }
  return out + text.substr(at);
}

}  // namespace idapbc
