#include "codegen/templates.hpp"

#include <stdexcept>

namespace idapbc {

const std::string& template_text(const std::string& name) {
  const auto& all = embedded_templates();
  const auto it = all.find(name);
  if (it == all.end()) throw std::logic_error("no template named " + name);
  return it->second;
}

}  // namespace idapbc
