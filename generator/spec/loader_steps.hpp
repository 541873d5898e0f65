// The steps of load_spec_text, in order, sharing the names and symbols
// declared so far. Internal to the spec stage.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "spec/expression_parser.hpp"
#include "spec/identifiers.hpp"
#include "spec/spec.hpp"
#include "spec/toml_access.hpp"

namespace idapbc {

/// What the steps share: the spec being filled, its top-level table, the
/// symbols expressions may use and every name taken.
struct LoadContext {
  Spec& spec;
  const TableReader& top;
  SymbolTable symbols;
  NameRegistry names;
};

/// Takes `name` for `owner` ("a parameter", "the velocity of coordinate
/// 'q1'"): fails at `node` if the name is invalid or already taken.
void claim_name(LoadContext& ctx, const toml::node& node, const std::string& name,
                const std::string& owner, NameUse use = NameUse::Symbol);
/// The same, failing at `at` (a TOML key: a definition's name).
void claim_name_at(LoadContext& ctx, const SourceLoc& at, const std::string& name,
                   const std::string& owner, NameUse use = NameUse::Symbol);

/// The table under `key`: nullptr when absent and optional; fails when it is
/// missing and required ("missing section [model]") or not a table.
const toml::table* section(const LoadContext& ctx, const std::string& key, bool required);

/// The array of tables under `key` ([[coordinates]]): empty when absent and
/// optional; fails when it is missing or empty and required.
std::vector<const toml::table*> table_array(const LoadContext& ctx, const std::string& key,
                                            bool required);

/// The keys of [uncertainty] (read in two steps: names, then Phi).
const std::vector<std::string>& uncertainty_keys();

/// Fails unless every adaptation gain in `gamma` (read from the array
/// `node`) is positive: Gamma = diag(gamma) > 0.
void check_adaptation_gains(const Spec& spec, const toml::node& node,
                            const std::vector<double>& gamma);

/// Step 1: system name, coordinates, momenta, parameters, gains, inputs and
/// uncertain parameters, with their symbols, domains and nominal values.
void load_declarations(LoadContext& ctx);

/// Step 2: [definitions], in file order, each checked against the names
/// declared and the definitions above it.
void load_definitions(LoadContext& ctx);

/// Step 3: [model], [design] and [uncertainty] expressions, with the matrix
/// checks.
void load_equations(LoadContext& ctx);

/// Step 4: [[scenarios]], every value resolved to numbers.
void load_scenarios(LoadContext& ctx);

}  // namespace idapbc
