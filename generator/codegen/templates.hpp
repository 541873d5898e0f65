// The text of templates/*.mustache, embedded into the binary at build time.
#pragma once

#include <map>
#include <string>

namespace idapbc {

/// Template file name (e.g. "controller.hpp.mustache") -> its text.
const std::map<std::string, std::string>& embedded_templates();

/// The text of one template; throws std::logic_error if it does not exist.
const std::string& template_text(const std::string& name);

}  // namespace idapbc
