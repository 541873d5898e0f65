// Rendering the text of emitted files from mustache templates.
#pragma once

#include <kainjow/mustache.hpp>

#include <string>

namespace idapbc {

/// Renders the mustache template `template_text` with `data`.
///
/// Nothing is ever HTML-escaped ({{x}} and {{{x}}} both insert x as is, so
/// `a < b` stays `a < b`). Strict: every variable, section and partial tag
/// must name data that exists in the context (give an unused section an
/// explicit `false` or an empty list), because a misspelt tag that renders
/// as nothing would be wrong code. Throws CodegenError naming the template on
/// a syntax error (with line and column) or on tags without data.
std::string render_template(const std::string& template_name, const std::string& template_text,
                            const kainjow::mustache::data& data);

}  // namespace idapbc
