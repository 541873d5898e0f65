// Step 1 of loading: every declared name and its symbol. Names are claimed
// before any value is read, so that a value mentioning a later-declared
// name gets "'L' is a parameter" rather than "unknown symbol".
#include <fmt/format.h>

#include <tuple>

#include "spec/loader_steps.hpp"
#include "spec/value_reader.hpp"

namespace idapbc {
namespace {

const std::vector<std::string> kCoordinateKeys = {"name", "label", "unit", "domain"};
const std::vector<std::string> kConstantKeys = {"name", "label", "unit", "value", "positive"};
const std::vector<std::string> kInputKeys = {"name", "label", "unit"};

void declare_coordinates(LoadContext& ctx) {
  Spec& spec = ctx.spec;
  for (const toml::table* table : table_array(ctx, "coordinates", true)) {
    const TableReader t(spec, *table, "[[coordinates]]", kCoordinateKeys);
    Coordinate c;
    c.name = t.string("name");
    const toml::node& name_node = t.get("name");
    c.loc = loc_of(spec, name_node);
    claim_name(ctx, name_node, c.name, "a coordinate");
    claim_name(ctx, name_node, c.name + "_dot", "the velocity of coordinate '" + c.name + "'");
    claim_name(ctx, name_node, c.name + "_ddot", "the acceleration of coordinate '" + c.name + "'");
    c.label = t.text_or("label", c.name);
    c.unit = t.text_or("unit", "");
    c.q = GiNaC::realsymbol(c.name);
    c.q_dot = GiNaC::realsymbol(c.name + "_dot");
    c.q_ddot = GiNaC::realsymbol(c.name + "_ddot");
    ctx.symbols.add(c.name, c.q, SymbolKind::Coordinate);
    ctx.symbols.add(c.name + "_dot", c.q_dot, SymbolKind::Velocity);
    ctx.symbols.add(c.name + "_ddot", c.q_ddot, SymbolKind::Acceleration);
    spec.coordinates.push_back(c);
  }
}

void declare_momenta(LoadContext& ctx) {
  Spec& spec = ctx.spec;
  const toml::node& node = ctx.top.get("momenta");
  const std::vector<std::string> names = expect_strings(spec, node, "momenta");
  if (names.size() != spec.n())
    spec.fail(loc_of(spec, node), fmt::format("momenta must have {} entries (n), got {}", spec.n(),
                                              names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    claim_name(ctx, *node.as_array()->get(i), names[i], "a momentum");
    spec.momenta.emplace_back(names[i]);
    spec.momentum_names.push_back(names[i]);
    ctx.symbols.add(names[i], spec.momenta.back(), SymbolKind::Momentum);
  }
}

/// Parameters, gains and design constants: declared here, values read in
/// read_values.
void declare_constants(LoadContext& ctx, const std::string& key, std::vector<Constant>& out,
                       SymbolKind kind, bool positive_by_default) {
  const std::string owner = describe(kind);
  for (const toml::table* table : table_array(ctx, key, false)) {
    const TableReader t(ctx.spec, *table, "[[" + key + "]]", kConstantKeys);
    Constant c;
    c.name = t.string("name");
    c.loc = loc_of(ctx.spec, t.get("name"));
    claim_name(ctx, t.get("name"), c.name, owner);
    c.label = t.text_or("label", c.name);
    c.unit = t.text_or("unit", "");
    c.positive = t.bool_or("positive", positive_by_default);
    if (c.positive)
      c.symbol = GiNaC::possymbol(c.name);
    else
      c.symbol = GiNaC::realsymbol(c.name);
    ctx.symbols.add(c.name, c.symbol, kind);
    out.push_back(c);
  }
}

void declare_inputs(LoadContext& ctx) {
  for (const toml::table* table : table_array(ctx, "inputs", true)) {
    const TableReader t(ctx.spec, *table, "[[inputs]]", kInputKeys);
    Input u;
    u.name = t.string("name");
    u.loc = loc_of(ctx.spec, t.get("name"));
    claim_name(ctx, t.get("name"), u.name, "an input", NameUse::Input);
    u.label = t.text_or("label", u.name);
    u.unit = t.text_or("unit", "");
    ctx.symbols.add(u.name, GiNaC::ex(), SymbolKind::Input);
    ctx.spec.inputs.push_back(u);
  }
}

void declare_uncertain(LoadContext& ctx) {
  const toml::table* table = section(ctx, "uncertainty", false);
  if (!table) return;
  Spec& spec = ctx.spec;
  const TableReader t(spec, *table, "[uncertainty]", uncertainty_keys());
  const toml::node& names_node = t.get("parameters");
  const std::vector<std::string> names = expect_strings(spec, names_node, "parameters");
  const toml::node* labels_node = t.find("labels");
  const std::vector<std::string> labels =
      labels_node ? expect_strings(spec, *labels_node, "labels") : names;
  if (labels.size() != names.size())
    spec.fail(loc_of(spec, *labels_node), fmt::format("labels must have {} entries (k), got {}",
                                                      names.size(), labels.size()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    const toml::node& name_node = *names_node.as_array()->get(i);
    claim_name(ctx, name_node, names[i], "an uncertain parameter");
    claim_name(ctx, name_node, names[i] + "_hat",
               "the estimate of uncertain parameter '" + names[i] + "'");
    if (labels_node) check_free_text(spec, *labels_node->as_array()->get(i), "labels");
    UncertainParameter b;
    b.name = names[i];
    b.label = labels[i];
    b.beta = GiNaC::realsymbol(names[i]);
    b.beta_hat = GiNaC::realsymbol(names[i] + "_hat");
    b.loc = loc_of(spec, name_node);
    ctx.symbols.add(b.name, b.beta, SymbolKind::Uncertain);
    ctx.symbols.add(b.name + "_hat", b.beta_hat, SymbolKind::Estimate);
    spec.uncertain.push_back(b);
  }
}

/// Domains and nominal values, once every name is known.
void read_values(LoadContext& ctx) {
  Spec& spec = ctx.spec;
  const ValueReader values(spec, ctx.symbols);
  const auto coordinates = table_array(ctx, "coordinates", true);
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const TableReader t(spec, *coordinates[i], "[[coordinates]]", kCoordinateKeys);
    std::tie(spec.coordinates[i].lo, spec.coordinates[i].hi) = values.interval(t.get("domain"), "domain");
  }
  const auto read_constants = [&](const std::string& key, std::vector<Constant>& constants,
                                  const std::string& role) {
    const auto tables = table_array(ctx, key, false);
    for (std::size_t i = 0; i < tables.size(); ++i) {
      const TableReader t(spec, *tables[i], "[[" + key + "]]", kConstantKeys);
      Constant& c = constants[i];
      c.value = values.constant(t.get("value"), "value");
      if (c.positive && !(c.value > 0))
        spec.fail(loc_of(spec, t.get("value")),
                  fmt::format("{} '{}' is declared positive, but its value is {}", role, c.name,
                              c.value));
    }
  };
  read_constants("parameters", spec.parameters, "parameter");
  read_constants("gains", spec.gains, "gain");
  read_constants("design_constants", spec.design_constants, "design constant");
}

}  // namespace

const std::vector<std::string>& uncertainty_keys() {
  static const std::vector<std::string> keys = {"parameters", "labels", "Phi", "gamma", "law"};
  return keys;
}

void load_declarations(LoadContext& ctx) {
  Spec& spec = ctx.spec;
  const TableReader& top = ctx.top;
  spec.name = top.string("name");
  claim_name(ctx, top.get("name"), spec.name, "the system");
  spec.title = top.text_or("title", spec.name);
  spec.description = top.text_or("description", "");

  declare_coordinates(ctx);
  declare_momenta(ctx);
  declare_constants(ctx, "parameters", spec.parameters, SymbolKind::Parameter, false);
  declare_constants(ctx, "gains", spec.gains, SymbolKind::Gain, true);
  // Not positive unless declared so: a design constant may have either sign
  // (an off-diagonal entry of M_d).
  declare_constants(ctx, "design_constants", spec.design_constants, SymbolKind::Design, false);
  declare_inputs(ctx);
  declare_uncertain(ctx);
  read_values(ctx);
}

}  // namespace idapbc
