#include "spec/spec_loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>

#include "spec/input_limits.hpp"
#include "spec/loader_steps.hpp"
#include "spec/toml_guard.hpp"

namespace idapbc {

namespace {

/// `name` with control characters written as escapes (a newline as \n), so
/// that an error quoting a hostile name stays on one line.
std::string printable(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (byte < 0x20 || byte == 0x7f) out += "\\x" + std::string(1, "0123456789abcdef"[byte >> 4]) + "0123456789abcdef"[byte & 15];
    else out += c;
  }
  return out;
}

}  // namespace

void claim_name(LoadContext& ctx, const toml::node& node, const std::string& name,
                const std::string& owner, NameUse use) {
  if (const std::string problem = name_problem(name, use); !problem.empty())
    ctx.spec.fail(loc_of(ctx.spec, node),
                  "invalid name '" + printable(name) + "' for " + owner + ": " + problem);
  if (const auto previous = ctx.names.claim(name, owner))
    ctx.spec.fail(loc_of(ctx.spec, node),
                  "name '" + name + "' of " + owner + " is already used by " + *previous);
}

const toml::table* section(const LoadContext& ctx, const std::string& key, bool required) {
  const toml::node* node = ctx.top.find(key);
  if (!node) {
    if (required) ctx.spec.fail({ctx.spec.path, 0, 0}, "missing section [" + key + "]");
    return nullptr;
  }
  if (const auto* table = node->as_table()) return table;
  ctx.spec.fail(loc_of(ctx.spec, *node), "'" + key + "' must be a table ([" + key + "])");
}

std::vector<const toml::table*> table_array(const LoadContext& ctx, const std::string& key,
                                            bool required) {
  std::vector<const toml::table*> tables;
  const toml::node* node = ctx.top.find(key);
  if (node) {
    const std::string type_error = "'" + key + "' must be an array of tables ([[" + key + "]])";
    const auto* array = node->as_array();
    if (!array) ctx.spec.fail(loc_of(ctx.spec, *node), type_error);
    for (const auto& item : *array) {
      if (!item.is_table()) ctx.spec.fail(loc_of(ctx.spec, item), type_error);
      tables.push_back(item.as_table());
    }
  }
  if (tables.empty() && required)
    ctx.spec.fail({ctx.spec.path, 0, 0}, "missing section [[" + key + "]]");
  return tables;
}

Spec load_spec_text(const std::string& text, const std::string& path) {
  Spec spec;
  spec.path = path;
  spec.text = text;

  if (text.size() > limits::kSpecBytes)
    spec.fail({path, 0, 0}, fmt::format("the spec is {} bytes long; the limit is {} bytes (1 MiB)",
                                        text.size(), limits::kSpecBytes));
  // toml++ 3.3 has undefined behaviour on some non-ASCII input (toml_guard.hpp).
  if (const auto problem = toml_text_problem(text)) {
    const std::size_t at = problem->offset;
    const std::size_t newline = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
    const std::size_t column = newline == std::string::npos ? at + 1 : at - newline;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    spec.fail({path, static_cast<int>(line), static_cast<int>(column)}, problem->what);
  }

  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(path));
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    std::string description(e.description());
    if (!description.empty()) description[0] = static_cast<char>(std::tolower(description[0]));
    spec.fail({path, static_cast<int>(begin.line), static_cast<int>(begin.column)},
              "invalid TOML: " + description);
  }

  const TableReader top(spec, root, "",
                        {"name", "title", "description", "momenta", "coordinates", "parameters",
                         "gains", "inputs", "model", "design", "uncertainty", "scenarios"});
  LoadContext ctx{spec, top, {}, {}};
  load_declarations(ctx);
  load_equations(ctx);
  load_scenarios(ctx);
  return spec;
}

Spec load_spec(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open the spec file");
  // Read one byte more than the limit, not the whole of a huge file.
  std::string text(limits::kSpecBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError({path, 0, 0}, "cannot read the spec file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > limits::kSpecBytes)
    throw InputError({path, 0, 0}, fmt::format("the spec is longer than the limit of {} bytes (1 MiB)",
                                               limits::kSpecBytes));
  return load_spec_text(text, path);
}

}  // namespace idapbc
