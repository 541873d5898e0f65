#include "spec/spec.hpp"

namespace idapbc {

std::string Spec::line_text(int line) const {
  if (line < 1) return {};
  std::size_t begin = 0;
  for (int i = 1; i < line; ++i) {
    begin = text.find('\n', begin);
    if (begin == std::string::npos) return {};
    ++begin;
  }
  std::size_t end = text.find('\n', begin);
  if (end == std::string::npos) end = text.size();
  if (end > begin && text[end - 1] == '\r') --end;  // CRLF files
  return text.substr(begin, end - begin);
}

std::vector<const Constant*> Spec::prm_constants() const {
  std::vector<const Constant*> out;
  for (const auto* group : {&parameters, &gains, &design_constants})
    for (const Constant& c : *group) out.push_back(&c);
  return out;
}

void Spec::fail(const SourceLoc& loc, const std::string& message) const {
  throw InputError(loc, message, line_text(loc.line));
}

}  // namespace idapbc
