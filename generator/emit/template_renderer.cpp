#include "emit/template_renderer.hpp"

#include <set>

#include "emit/codegen_error.hpp"

namespace idapbc {
namespace {

namespace mstch = kainjow::mustache;

/// A context that remembers every name it could not resolve.
class StrictContext final : public mstch::context<std::string> {
 public:
  explicit StrictContext(const mstch::data* data) : context(data) {}

  const mstch::data* get(const std::string& name) const override {
    const mstch::data* found = context::get(name);
    if (found == nullptr) missing_.insert(name);
    return found;
  }
  const mstch::data* get_partial(const std::string& name) const override {
    const mstch::data* found = context::get_partial(name);
    if (found == nullptr) missing_.insert(">" + name);
    return found;
  }
  const std::set<std::string>& missing() const { return missing_; }

 private:
  mutable std::set<std::string> missing_;  // get() is const in kainjow's interface
};

/// "line L, column C" of a byte offset in `text` (both 1-based).
std::string position_of(const std::string& text, size_t offset) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// kainjow reports "<what> at <offset>"; say where that is.
std::string describe_syntax_error(const std::string& text, const std::string& message) {
  const size_t at = message.rfind(" at ");
  if (at == std::string::npos) return message;
  const std::string offset = message.substr(at + 4);
  if (offset.empty() || offset.find_first_not_of("0123456789") != std::string::npos) return message;
  return message.substr(0, at) + " at " + position_of(text, std::stoul(offset));
}

}  // namespace

std::string render_template(const std::string& template_name, const std::string& template_text,
                            const mstch::data& data) {
  mstch::mustache compiled{template_text};
  if (!compiled.is_valid())
    throw CodegenError("template " + template_name + ": " +
                       describe_syntax_error(template_text, compiled.error_message()));
  compiled.set_custom_escape([](const std::string& s) { return s; });

  StrictContext context{&data};
  std::string text = compiled.render(context);
  if (!compiled.is_valid())
    throw CodegenError("template " + template_name + ": " + compiled.error_message());
  if (!context.missing().empty()) {
    std::string names;
    for (const std::string& name : context.missing()) names += (names.empty() ? "" : ", ") + name;
    throw CodegenError("template " + template_name + ": no data for " + names);
  }
  return text;
}

}  // namespace idapbc
