#include "sweep_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "object_cache.hpp"
#include "overrides.hpp"
#include "steppers.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace {

// The vectors whose entries an axis may name, with their sizes.
int vector_size(const idapbc_system& system, const std::string& name) {
  if (name == "q0" || name == "q_dot0" || name == "p0") return system.n;
  if (name == "beta_hat0" || name == "beta_true" || name == "gamma") return system.k;
  return -1;
}

// One value as `--set` reads it back exactly (shortest round-trip decimal).
std::string number_text(double x) { return fmt::format("{}", x); }

// A trial assignment of `value` to the axis name, through apply_overrides,
// so that an axis takes exactly the names and values `--set` takes.
void check_axis_name(const idapbc_system& system, const RunSetup& base, const Axis& axis,
                     double value) {
  std::string assignment;
  if (const auto entry = vector_entry(axis.name)) {
    const int size = vector_size(system, entry->first);
    if (size < 0)
      throw UserError(
          fmt::format("axis '{}': '{}' is not a vector (q0, q_dot0, p0, beta_hat0, beta_true, gamma)",
                      axis.name, entry->first));
    if (entry->second >= size)
      throw UserError(fmt::format("axis '{}': {} has {} entries", axis.name, entry->first, size));
    // The initial momentum is not a --set name: run_setup turns it into q_dot0.
    if (entry->first == "p0") return;
    std::vector<double> v = entry->first == "q0"          ? base.q0
                            : entry->first == "q_dot0"    ? base.q_dot0
                            : entry->first == "beta_hat0" ? base.beta_hat0
                            : entry->first == "beta_true" ? base.beta_true
                                                          : std::vector<double>();
    if (entry->first == "gamma")
      for (int i = 0; i < system.k; ++i) v.push_back(base.prm[gamma_index(system, i)]);
    v[entry->second] = value;
    std::string text;
    for (double x : v) text += (text.empty() ? "" : ",") + number_text(x);
    assignment = entry->first + "=" + text;
  } else {
    if (vector_size(system, axis.name) >= 0)
      throw UserError(
          fmt::format("axis '{}': a vector; sweep one entry, e.g. '{}[1]'", axis.name, axis.name));
    assignment = axis.name + "=" + number_text(value);
  }
  RunSetup trial = base;
  try {
    apply_overrides(system, {assignment}, trial);
  } catch (const UserError& e) {
    throw UserError(fmt::format("axis '{}': {}", axis.name, e.what()));
  }
}

// The same number whatever the vector entry is called: "gamma[2]" is "gamma2".
std::string axis_target(const idapbc_system& system, const std::string& name) {
  if (const auto entry = vector_entry(name);
      entry && entry->first == "gamma" && entry->second < system.k)
    return system.prm_info[gamma_index(system, entry->second)].name;
  return name;
}

}  // namespace

const char* axis_kind_name(AxisKind kind) {
  switch (kind) {
    case AxisKind::Grid:
      return "grid";
    case AxisKind::List:
      return "list";
    case AxisKind::Uniform:
      return "uniform";
    case AxisKind::Normal:
      return "normal";
  }
  return "?";
}

double Axis::value(int i) const {
  if (kind == AxisKind::List) return values.at(static_cast<std::size_t>(i));
  if (points <= 1 || i == 0) return a;
  if (i == points - 1) return b;
  // A weighted mean of the ends: -0.96, not -0.9600000000000001, on a grid
  // from -1.6 to 1.6.
  const double last = static_cast<double>(points - 1);
  return (a * (last - static_cast<double>(i)) + b * static_cast<double>(i)) / last;
}

std::string sweep_controller_name(const SweepController& c) {
  return c.controller == Controller::Standard ? "standard" : law_name(c.law);
}

SweepController parse_sweep_controller(const std::string& name) {
  if (name == "standard") return {Controller::Standard, IDAPBC_LAW_PAPER};
  if (name == "paper") return {Controller::Adaptive, IDAPBC_LAW_PAPER};
  if (name == "matched") return {Controller::Adaptive, IDAPBC_LAW_MATCHED};
  throw UserError(
      fmt::format("unknown controller '{}' (expected standard, paper or matched)", name));
}

std::optional<std::pair<std::string, int>> vector_entry(const std::string& name) {
  const std::size_t open = name.find('[');
  if (open == std::string::npos) return std::nullopt;
  const std::string digits = name.substr(open + 1, name.size() - open - 2);
  const bool well_formed =
      name.back() == ']' && open > 0 && !digits.empty() && digits.size() < 6 &&
      std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!well_formed || std::stoi(digits) < 1)
    throw UserError(fmt::format(
        "axis '{}': expected NAME or VECTOR[i] with i = 1, 2, ... (e.g. 'q0[2]')", name));
  return std::make_pair(name.substr(0, open), std::stoi(digits) - 1);
}

RunSetup plan_base_setup(const idapbc_system& system, const SweepPlan& plan) {
  int index = 0;
  if (!plan.scenario.empty()) {
    index = find_scenario(system, plan.scenario);
  } else if (system.n_scenarios != 1) {
    std::string names;
    for (int i = 0; i < system.n_scenarios; ++i)
      names += fmt::format("{}{}", i ? ", " : "", system.scenarios[i].name);
    throw UserError(fmt::format("{} has {} scenarios: choose one with --scenario ({})", system.name,
                                system.n_scenarios, names));
  }
  RunSetup setup = scenario_setup(system, index);
  apply_overrides(system, plan.scenario_hardware, setup);
  apply_overrides(system, plan.set, setup);
  return setup;
}

void validate_plan(const idapbc_system& system, const SweepPlan& plan) {
  validate_integration_options(plan.integration);
  if (plan.controllers.empty()) throw UserError("a sweep needs at least one controller");
  std::set<std::string> controllers;
  for (const SweepController& c : plan.controllers)
    if (!controllers.insert(sweep_controller_name(c)).second)
      throw UserError(fmt::format("controller '{}' is given twice", sweep_controller_name(c)));
  if (!(plan.tolerance > 0) || !std::isfinite(plan.tolerance))
    throw UserError(fmt::format("the tolerance must be positive, got {}", plan.tolerance));
  const RunSetup base = plan_base_setup(system, plan);
  validate_setup(system, base);

  std::set<std::string> targets;
  bool any_sampled = false;
  for (const Axis& axis : plan.axes) {
    const auto range = [&](const char* what) {
      return fmt::format("axis '{}': {} ({} {:g} to {:g})", axis.name, what,
                         axis_kind_name(axis.kind), axis.a, axis.b);
    };
    for (double x : {axis.a, axis.b})
      if (!std::isfinite(x)) throw UserError(range("the bounds must be finite numbers"));
    switch (axis.kind) {
      case AxisKind::Grid:
        if (axis.points < 1)
          throw UserError(fmt::format("axis '{}': a grid of {} points", axis.name, axis.points));
        if (axis.points > 1 && !(axis.a != axis.b)) throw UserError(range("an empty range"));
        break;
      case AxisKind::List:
        if (axis.values.empty()) throw UserError(fmt::format("axis '{}': no values", axis.name));
        for (double x : axis.values)
          if (!std::isfinite(x))
            throw UserError(fmt::format("axis '{}': {} is not a finite number", axis.name, x));
        break;
      case AxisKind::Uniform:
        if (!(axis.b > axis.a)) throw UserError(range("an empty range (needs low < high)"));
        break;
      case AxisKind::Normal:
        if (!(axis.b > 0)) throw UserError(range("the standard deviation must be positive"));
        break;
    }
    any_sampled = any_sampled || axis.sampled();
    if (!targets.insert(axis_target(system, axis.name)).second)
      throw UserError(fmt::format("axis '{}' is swept twice", axis.name));
    const double probe = axis.kind == AxisKind::List ? axis.values.front() : axis.a;
    check_axis_name(system, base, axis, probe);
  }
  if (any_sampled && plan.samples < 1)
    throw UserError(
        fmt::format("uniform and normal axes need --samples N >= 1, got {}", plan.samples));
  if (!any_sampled && plan.samples != 0)
    throw UserError("--samples without a uniform or normal axis draws nothing");
  if (plan.samples < 0) throw UserError("--samples must not be negative");
}

nlohmann::json plan_json(const idapbc_system& system, const SweepPlan& plan) {
  // Doubles as their shortest round-trip text: canonical whatever the JSON
  // library's own number printing.
  const auto num = [](double x) { return number_text(x); };
  nlohmann::json axes = nlohmann::json::array();
  for (const Axis& axis : plan.axes) {
    nlohmann::json a{{"name", axis.name}, {"kind", axis_kind_name(axis.kind)}};
    if (axis.kind == AxisKind::List) {
      a["values"] = nlohmann::json::array();
      for (double x : axis.values) a["values"].push_back(num(x));
    } else {
      a["a"] = num(axis.a);
      a["b"] = num(axis.b);
      if (axis.kind == AxisKind::Grid) a["points"] = axis.points;
    }
    axes.push_back(a);
  }
  nlohmann::json controllers = nlohmann::json::array();
  for (const SweepController& c : plan.controllers) controllers.push_back(sweep_controller_name(c));
  return {{"system", system.name},
          {"spec_hash", system.spec_hash},
          {"generator_version", system.generator_version},
          {"scenario", plan.scenario},
          {"set", plan.set},
          {"scenario_hardware", plan.scenario_hardware},
          {"axes", axes},
          {"samples", plan.samples},
          {"seed", std::to_string(plan.seed)},
          {"controllers", controllers},
          {"tolerance", num(plan.tolerance)},
          {"rtol", num(plan.integration.rtol)},
          {"atol", num(plan.integration.atol)},
          {"dt", num(plan.integration.dt)},
          {"rate_hz", num(plan.integration.rate_hz)},
          {"integrator", integrator_name(plan.integration.method)}};
}

std::string plan_hash(const idapbc_system& system, const SweepPlan& plan) {
  return fmt::format("{:016x}", fnv1a64(plan_json(system, plan).dump()));
}

}  // namespace idapbc::runtime
