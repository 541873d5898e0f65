// Step 4 of loading: [[scenarios]], with every value resolved to a number
// and q_dot0 = M(q0)^-1 p0 computed with the scenario's parameter values.
#include <Eigen/LU>
#include <fmt/format.h>

#include "spec/loader_steps.hpp"
#include "spec/set_values.hpp"
#include "spec/suggestion.hpp"
#include "spec/value_reader.hpp"

namespace idapbc {
namespace {

// The keys of a scenario: its own, then the hardware settings of its
// simulation (set_values.hpp).
const std::vector<std::string>& scenario_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"name", "title", "t_end", "q0", "p0", "q_dot0", "beta_hat0",
                                  "gamma", "beta_true", "set", "claims"};
    for (const std::string& name : hardware_setting_names()) k.push_back(name);
    return k;
  }();
  return keys;
}

/// `u_max = [20]`, `filter_cutoff = 50`, ...: constants, checked by the rules
/// --set and the runtime apply.
std::vector<std::pair<std::string, std::vector<double>>> read_hardware(const Spec& spec,
                                                                       const ValueReader& values,
                                                                       const TableReader& t) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (const std::string& name : hardware_setting_names()) {
    const toml::node* node = t.find(name);
    if (!node) continue;
    const char* size_name = "";
    const std::size_t size = hardware_setting_size(spec, name, &size_name);
    const std::vector<double> v = *size_name ? values.constants(*node, name, size, size_name)
                                             : std::vector<double>{values.constant(*node, name)};
    if (const std::string problem = hardware_values_problem(spec, name, v); !problem.empty())
      spec.fail(loc_of(spec, *node), problem);
    out.emplace_back(name, v);
  }
  return out;
}

/// `set = { kv = 20, L = 0.5 }`: values for declared parameters, gains and
/// design constants.
std::map<std::string, double> read_overrides(const LoadContext& ctx, const ValueReader& values,
                                             const toml::node& node) {
  const Spec& spec = ctx.spec;
  const auto* table = node.as_table();
  if (!table) spec.fail(loc_of(spec, node), "'set' must be a table of parameter and gain values");
  const std::vector<std::string> declared = constant_names(spec);

  std::map<std::string, double> out;
  for (const auto& [key, value] : *table) {
    const std::string name(key.str());
    const Constant* constant = find_constant(spec, name);
    if (!constant) {
      const auto& begin = key.source().begin;
      spec.fail({spec.path, static_cast<int>(begin.line), static_cast<int>(begin.column)},
                "'" + name + "' in 'set' is not a declared parameter, gain or design constant" +
                    did_you_mean(name, declared));
    }
    const double v = values.constant(value, "set." + name);
    if (const std::string problem = set_value_problem(*constant, v, "'set'"); !problem.empty())
      spec.fail(loc_of(spec, value), problem);
    out[name] = v;
  }
  return out;
}

/// q_dot0 = M(q0)^-1 p0 with the scenario's parameter values.
std::vector<double> velocities_from_momenta(const Spec& spec, const Scenario& s,
                                            const std::vector<double>& p0,
                                            const toml::node& p0_node) {
  GiNaC::exmap at;
  for (std::size_t i = 0; i < spec.n(); ++i) at[spec.coordinates[i].q] = GiNaC::numeric(s.q0[i]);
  for (const Constant* c : spec.prm_constants()) {
    const auto it = s.overrides.find(c->name);
    at[c->symbol] = GiNaC::numeric(it == s.overrides.end() ? c->value : it->second);
  }

  const auto n = static_cast<Eigen::Index>(spec.n());
  Eigen::MatrixXd M(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      GiNaC::ex v;
      try {
        v = spec.M.value(static_cast<unsigned>(i), static_cast<unsigned>(j)).subs(at).evalf();
      } catch (const std::exception&) {
        v = GiNaC::ex();  // a pole: reported below like any non-number
      }
      if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
        spec.fail(loc_of(spec, p0_node),
                  fmt::format("cannot convert 'p0' to velocities: M({},{}) is not a real number "
                              "at q0 with this scenario's parameters",
                              i + 1, j + 1));
      M(i, j) = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
  if (!lu.isInvertible())
    spec.fail(loc_of(spec, p0_node),
              "cannot convert 'p0' to velocities: M(q0) is singular with this scenario's parameters");
  const Eigen::VectorXd q_dot = lu.solve(Eigen::Map<const Eigen::VectorXd>(p0.data(), n));
  return {q_dot.data(), q_dot.data() + q_dot.size()};
}

Scenario read_scenario(LoadContext& ctx, const ValueReader& values, const toml::table& table) {
  const Spec& spec = ctx.spec;
  const TableReader t(spec, table, "[[scenarios]]", scenario_keys());
  Scenario s;
  s.name = t.string("name");
  s.loc = loc_of(spec, t.get("name"));
  claim_name(ctx, t.get("name"), s.name, "a scenario");
  s.title = t.text_or("title", s.name);
  if (const toml::node* t_end = t.find("t_end")) {
    s.t_end = values.constant(*t_end, "t_end");
    if (!(s.t_end > 0)) spec.fail(loc_of(spec, *t_end), fmt::format("'t_end' must be positive, got {}", s.t_end));
  }
  if (const toml::node* set = t.find("set")) s.overrides = read_overrides(ctx, values, *set);

  s.q0 = values.constants(t.get("q0"), "q0", spec.n(), "n");
  const toml::node* p0 = t.find("p0");
  const toml::node* q_dot0 = t.find("q_dot0");
  if (p0 && q_dot0) spec.fail(loc_of(spec, *q_dot0), "give either 'p0' or 'q_dot0', not both");
  if (p0)
    s.q_dot0 = velocities_from_momenta(spec, s, values.constants(*p0, "p0", spec.n(), "n"), *p0);
  else if (q_dot0)
    s.q_dot0 = values.constants(*q_dot0, "q_dot0", spec.n(), "n");
  else
    s.q_dot0.assign(spec.n(), 0.0);

  const auto optional_k = [&](const char* key, const std::vector<double>& fallback) {
    const toml::node* node = t.find(key);
    return node ? values.constants(*node, key, spec.k(), "k") : fallback;
  };
  const std::vector<double> zeros(spec.k(), 0.0);
  s.beta_hat0 = optional_k("beta_hat0", zeros);
  s.gamma = optional_k("gamma", spec.gamma);
  if (const toml::node* gamma = t.find("gamma")) check_adaptation_gains(spec, *gamma, s.gamma);
  s.beta_true = optional_k("beta_true", zeros);

  s.hardware = read_hardware(spec, values, t);

  if (const toml::node* claims = t.find("claims")) {
    s.claims = expect_strings(spec, *claims, "claims");
    for (const auto& claim : *claims->as_array()) check_free_text(spec, claim, "claims");
  }
  return s;
}

}  // namespace

void load_scenarios(LoadContext& ctx) {
  const ValueReader values(ctx.spec, ctx.symbols);
  for (const toml::table* table : table_array(ctx, "scenarios", false))
    ctx.spec.scenarios.push_back(read_scenario(ctx, values, *table));
}

}  // namespace idapbc
