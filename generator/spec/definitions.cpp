// Step 2 of loading: [definitions], named subexpressions. A definition may
// use the names declared and the definitions above it (file order, so no
// cycle can be written); a field may use a definition where it may use
// everything the definition uses. Every use has the value written out, so
// the later stages see plain expressions; the names survive for display
// (Spec::definitions).
#include <fmt/format.h>

#include <algorithm>

#include "spec/loader_steps.hpp"
#include "spec/value_reader.hpp"

namespace idapbc {
namespace {

using K = SymbolKind;

/// What a definition may use: anything an expression of some field may.
ExpressionField definition_field(const std::string& name) {
  ExpressionField field{"definition '" + name + "'",
                        {K::Coordinate, K::Velocity, K::Acceleration, K::Momentum, K::Parameter,
                         K::Gain, K::Design}};
  field.definition = name;
  return field;
}

SourceLoc key_loc(const Spec& spec, const toml::key& key) {
  const auto& begin = key.source().begin;
  return {spec.path, static_cast<int>(begin.line), static_cast<int>(begin.column)};
}

}  // namespace

void load_definitions(LoadContext& ctx) {
  Spec& spec = ctx.spec;
  const toml::table* table = section(ctx, "definitions", false);
  if (!table) return;
  // toml++ keeps a table's keys sorted; the file's order is the order of
  // their source positions.
  std::vector<std::pair<const toml::key*, const toml::node*>> entries;
  for (const auto& [key, value] : *table) entries.emplace_back(&key, &value);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto& x = a.first->source().begin;
    const auto& y = b.first->source().begin;
    return x.line != y.line ? x.line < y.line : x.column < y.column;
  });

  // Every name first, so that a use of a later one says so.
  for (const auto& [key, value] : entries) {
    const std::string name(key->str());
    const SourceLoc at = key_loc(spec, *key);
    claim_name_at(ctx, at, name, "a definition");
    ctx.symbols.declare_definition(name, at.line);
  }

  for (const auto& [key, value] : entries) {
    const std::string name(key->str());
    if (!value->is_string() && !value->is_number())
      spec.fail(loc_of(spec, *value),
                "definition '" + name + "' must be a string (an expression) or a number");
    Definition d;
    d.name = name;
    d.loc = key_loc(spec, *key);
    d.symbol = GiNaC::realsymbol(name);
    ExpressionUses uses;
    ExpressionCost cost;
    if (const auto* text = value->as_string()) {
      d.text = text->get();
      try {
        d.value = parse_expression(d.text, definition_field(name), ctx.symbols, &uses, &cost);
      } catch (const ExpressionError& e) {
        spec.fail(char_loc(spec, *value, e.offset()), e.what());
      }
    } else {
      // A number, exactly (0.1 is 1/10), as every number of a spec.
      d.value = ValueReader(spec, ctx.symbols).expression(*value, definition_field(name));
      d.text = value->is_integer() ? std::to_string(value->as_integer()->get())
                                   : fmt::format("{}", value->as_floating_point()->get());
      cost.value = GiNaC::ex_to<GiNaC::numeric>(d.value).to_double();
    }
    ctx.symbols.define(name, d.value, uses, cost);
    spec.definitions.push_back(d);
  }
}

}  // namespace idapbc
