#include "cli/sweep_cli.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "cli/option_text.hpp"
#include "cli/set_option.hpp"
#include "cli/simulate_cli.hpp"
#include "object_cache.hpp"
#include "spec/exact_number.hpp"
#include "spec/expression_parser.hpp"
#include "spec/set_values.hpp"
#include "spec/spec_loader.hpp"
#include "spec/value_reader.hpp"
#include "steppers.hpp"
#include "sweep_command.hpp"
#include "user_error.hpp"

namespace idapbc::cli {

namespace fs = std::filesystem;
using runtime::UserError;

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(trim_blanks(text.substr(start, at - start)));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

// A number as a spec constant is written: "0.5", "-91.7*pi/180".
double value_of(const std::string& text, const std::string& where) {
  const SymbolTable no_symbols;
  try {
    return constant_from_text(text, where, no_symbols);
  } catch (const ExpressionError& e) {
    throw UserError(fmt::format("{}: '{}' is not a number ({})", where, text, e.what()));
  } catch (const std::domain_error& e) {
    throw UserError(fmt::format("{}: '{}' is not a number ({})", where, text, e.what()));
  }
}

int count_of(double x, const std::string& where) {
  if (!(x >= 0) || x != static_cast<double>(static_cast<long>(x)) || x > 1e8)
    throw UserError(fmt::format("{}: expected a whole number from 0 to 1e8, got {}", where, x));
  return static_cast<int>(x);
}

// "NAME=grid:FROM:TO:POINTS", "NAME=values:A,B,C", "NAME=uniform:LO:HI",
// "NAME=normal:MEAN:SD".
runtime::Axis parse_axis(const std::string& text) {
  const std::string where = fmt::format("--axis '{}'", text);
  const std::size_t equals = text.find('=');
  const std::size_t colon = text.find(':', equals == std::string::npos ? 0 : equals);
  if (equals == std::string::npos || colon == std::string::npos)
    throw UserError(fmt::format(
        "{}: expected NAME=grid:FROM:TO:POINTS, NAME=values:A,B,..., NAME=uniform:LOW:HIGH or "
        "NAME=normal:MEAN:SD",
        where));
  runtime::Axis axis;
  axis.name = trim_blanks(text.substr(0, equals));
  const std::string kind = trim_blanks(text.substr(equals + 1, colon - equals - 1));
  const std::string rest = text.substr(colon + 1);
  const auto fields = [&](std::size_t expected) {
    std::vector<std::string> f = split(rest, ':');
    if (f.size() != expected)
      throw UserError(
          fmt::format("{}: {} takes {} numbers separated by ':'", where, kind, expected));
    return f;
  };
  if (kind == "grid") {
    const auto f = fields(3);
    axis.kind = runtime::AxisKind::Grid;
    axis.a = value_of(f[0], where);
    axis.b = value_of(f[1], where);
    axis.points = count_of(value_of(f[2], where), where);
  } else if (kind == "values") {
    axis.kind = runtime::AxisKind::List;
    for (const std::string& v : split(rest, ',')) axis.values.push_back(value_of(v, where));
  } else if (kind == "uniform" || kind == "normal") {
    const auto f = fields(2);
    axis.kind = kind == "uniform" ? runtime::AxisKind::Uniform : runtime::AxisKind::Normal;
    axis.a = value_of(f[0], where);
    axis.b = value_of(f[1], where);
  } else {
    throw UserError(
        fmt::format("{}: unknown kind '{}' (grid, values, uniform or normal)", where, kind));
  }
  return axis;
}

// A plan file's number: a TOML number or a string constant expression.
double toml_number(const toml::node& node, const std::string& where) {
  if (const auto* x = node.as_floating_point()) return x->get();
  if (const auto* x = node.as_integer()) return static_cast<double>(x->get());
  if (const auto* x = node.as_string()) return value_of(x->get(), where);
  throw UserError(fmt::format("{}: expected a number", where));
}

std::string at(const std::string& file, const toml::node& node) {
  const auto& s = node.source().begin;
  return fmt::format("{}:{}:{}", file, s.line, s.column);
}

std::vector<double> toml_numbers(const std::string& file, const toml::node& node,
                                 std::size_t expected) {
  const toml::array* array = node.as_array();
  if (!array || (expected && array->size() != expected))
    throw UserError(fmt::format("{}: expected an array of {} numbers", at(file, node),
                                expected ? std::to_string(expected) : "some"));
  std::vector<double> values;
  for (const toml::node& x : *array) values.push_back(toml_number(x, at(file, x)));
  return values;
}

// The plan file (docs/sweeps.md, "Plan files") into `plan` and the
// options it gives; the command line overrides them.
void read_plan_file(const std::string& file, runtime::SweepPlan& plan,
                    std::vector<std::string>& controllers) {
  toml::table table;
  try {
    table = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    const auto& s = e.source().begin;
    throw UserError(fmt::format("{}:{}:{}: {}", file, s.line, s.column, e.description()));
  }
  static const std::set<std::string> keys{"scenario", "controllers", "set",  "samples",
                                          "seed",     "tolerance",   "axis", "rtol",
                                          "atol",     "dt",          "rate", "description",
                                          "integrator"};
  for (const auto& [key, node] : table)
    if (!keys.count(std::string(key.str())))
      throw UserError(
          fmt::format("{}: unknown key '{}' in a sweep plan", at(file, node), key.str()));
  if (const auto* s = table["scenario"].as_string()) plan.scenario = s->get();
  if (const toml::array* c = table["controllers"].as_array())
    for (const toml::node& x : *c) {
      if (!x.is_string())
        throw UserError(fmt::format("{}: expected a controller name", at(file, x)));
      controllers.push_back(x.as_string()->get());
    }
  if (const toml::array* s = table["set"].as_array())
    for (const toml::node& x : *s) {
      if (!x.is_string()) throw UserError(fmt::format("{}: expected \"NAME=VALUE\"", at(file, x)));
      plan.set.push_back(x.as_string()->get());
    }
  const auto number = [&](const char* key, auto& target) {
    if (const toml::node* n = table.get(key))
      target = static_cast<std::decay_t<decltype(target)>>(toml_number(*n, at(file, *n)));
  };
  if (const toml::node* n = table.get("samples"))
    plan.samples = count_of(toml_number(*n, at(file, *n)), at(file, *n));
  if (const toml::node* n = table.get("seed"))
    plan.seed = static_cast<std::uint64_t>(count_of(toml_number(*n, at(file, *n)), at(file, *n)));
  number("tolerance", plan.tolerance);
  number("rtol", plan.integration.rtol);
  number("atol", plan.integration.atol);
  number("dt", plan.integration.dt);
  number("rate", plan.integration.rate_hz);
  if (const toml::node* n = table.get("integrator")) {
    if (!n->is_string()) throw UserError(fmt::format("{}: expected an integrator name", at(file, *n)));
    try {
      plan.integration.method = runtime::parse_integrator(n->as_string()->get());
    } catch (const UserError& e) {
      throw UserError(fmt::format("{}: {}", at(file, *n), e.what()));
    }
  }
  if (const toml::node* axes = table.get("axis")) {
    const toml::array* list = axes->as_array();
    if (!list) throw UserError(fmt::format("{}: expected [[axis]] tables", at(file, *axes)));
    for (const toml::node& node : *list) {
      const toml::table* t = node.as_table();
      if (!t) throw UserError(fmt::format("{}: expected an [[axis]] table", at(file, node)));
      runtime::Axis axis;
      const auto* name = (*t)["name"].as_string();
      if (!name) throw UserError(fmt::format("{}: an axis needs a name", at(file, node)));
      axis.name = name->get();
      int kinds = 0;
      for (const auto& [key, value] : *t) {
        const std::string k(key.str());
        const std::string where = at(file, value);
        if (k == "name") continue;
        ++kinds;
        if (k == "grid") {
          const auto v = toml_numbers(file, value, 3);
          axis.kind = runtime::AxisKind::Grid;
          axis.a = v[0];
          axis.b = v[1];
          axis.points = count_of(v[2], where);
        } else if (k == "values") {
          axis.kind = runtime::AxisKind::List;
          axis.values = toml_numbers(file, value, 0);
        } else if (k == "uniform" || k == "normal") {
          const auto v = toml_numbers(file, value, 2);
          axis.kind = k == "uniform" ? runtime::AxisKind::Uniform : runtime::AxisKind::Normal;
          axis.a = v[0];
          axis.b = v[1];
        } else {
          throw UserError(fmt::format(
              "{}: unknown axis key '{}' (name and one of grid, values, uniform, normal)", where,
              k));
        }
      }
      if (kinds != 1)
        throw UserError(
            fmt::format("{}: axis '{}' needs exactly one of grid, values, uniform, normal",
                        at(file, node), axis.name));
      plan.axes.push_back(axis);
    }
  }
}

// Each value an axis can take is checked by the spec's own rule for that
// name (a parameter declared positive stays positive), as --set is; drawn
// values are checked per run (SweepPlan::positive_prm).
void check_axis_values(const Spec& spec, const runtime::Axis& axis) {
  const Constant* constant = find_constant(spec, axis.name);
  if (!constant) return;
  std::vector<double> values = axis.values;
  if (axis.kind == runtime::AxisKind::Grid || axis.kind == runtime::AxisKind::Uniform)
    values = {axis.a, axis.b};
  for (double x : values)
    if (const std::string problem = set_value_problem(*constant, x, "--axis"); !problem.empty())
      throw UserError(fmt::format("axis '{}': {}", axis.name, problem));
}

}  // namespace

CLI::App* add_sweep_command(CLI::App& app, SweepArgs& args, CLI::App*& merge) {
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a plan of many simulations (initial states, true parameters, gains, "
      "controllers) on every core: runs.csv, summary.json, basin maps (docs/sweeps.md)");
  cmd->require_subcommand(0, 1);
  cmd->add_option("SPEC", args.spec, "System spec (TOML)");
  cmd->add_option("--plan", args.plan, "Sweep plan file (TOML; see docs/sweeps.md)");
  cmd->add_option("--scenario", args.scenario, "Scenario every run starts from");
  cmd->add_option("--controllers", args.controllers,
                  "Comma-separated: standard, paper, matched (default: the spec's law and "
                  "standard)");
  cmd->add_option("--set", args.set, "NAME=VALUE for every run, as simulate's --set; repeatable")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--axis", args.axes,
                  "NAME=grid:FROM:TO:POINTS, NAME=values:A,B,..., NAME=uniform:LOW:HIGH or "
                  "NAME=normal:MEAN:SD; NAME is any --set name or VECTOR[i] (q0[2], "
                  "beta_true[1]); repeatable, the first varies slowest")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--samples", args.samples, "Draws of the uniform and normal axes");
  cmd->add_option("--seed", args.seed, "Seed of the draws (default 1)");
  cmd->add_option("--tolerance", args.tolerance,
                  "Converged: |q(t_end) - q*| at most this (default 1e-3)")
      ->check(decimal_validator());
  cmd->add_option("--rtol", args.rtol, "Relative tolerance of the integrator (default 1e-9)")
      ->check(decimal_validator());
  cmd->add_option("--atol", args.atol, "Absolute tolerance of the integrator (default 1e-12)")
      ->check(decimal_validator());
  cmd->add_option("--dt", args.dt, "Output step the metrics are computed on (default 0.01 s)")
      ->check(decimal_validator());
  cmd->add_option("--rate", args.rate_hz, "Sampled-data controller at HZ (default: continuous)")
      ->check(decimal_validator());
  add_integrator_option(*cmd, args.integrator);
  cmd->add_option("--out", args.out_dir,
                  "Result folder (default results/<system>/sweep-<plan hash>)");
  cmd->add_option("--threads", args.threads, "Threads (default: every core)");
  cmd->add_flag("--resume", args.resume, "Keep the runs a killed sweep of this plan finished");
  cmd->add_option("--shard", args.shard,
                  "K/N: run only the runs with index % N == K (job arrays; then sweep merge)");
  cmd->add_flag("--no-plot", args.no_plot, "Do not run gnuplot");

  merge = cmd->add_subcommand("merge", "Merge the shard files of one sweep into its results");
  merge->add_option("DIR", args.merge_dirs, "Result folders holding runs.shard-K-of-N.csv")
      ->required();
  merge->add_option("--out", args.out_dir, "Where to write (default: the first DIR)");
  merge->add_flag("--no-plot", args.no_plot, "Do not run gnuplot");
  return cmd;
}

int sweep(const SweepArgs& args) {
  const SweepArgs& given = args;
  if (args.spec.empty()) throw UserError("sweep: a SPEC is required (or `sweep merge DIR...`)");
  // Everything the user typed is checked before the spec is compiled.
  runtime::SweepPlan plan;
  std::vector<std::string> controllers;
  if (!args.plan.empty()) read_plan_file(args.plan, plan, controllers);
  // The command line wins over the plan file.
  if (!given.controllers.empty()) controllers = split(given.controllers, ',');
  if (!args.scenario.empty()) plan.scenario = args.scenario;
  if (given.samples) plan.samples = *given.samples;
  if (given.seed) {
    if (*given.seed < 0)
      throw UserError(fmt::format("--seed must not be negative, got {}", *given.seed));
    plan.seed = static_cast<std::uint64_t>(*given.seed);
  }
  if (given.tolerance) plan.tolerance = *given.tolerance;
  plan.set.insert(plan.set.end(), args.set.begin(), args.set.end());
  for (const std::string& axis : args.axes) plan.axes.push_back(parse_axis(axis));
  if (args.rtol) plan.integration.rtol = *args.rtol;
  if (args.atol) plan.integration.atol = *args.atol;
  if (args.dt) plan.integration.dt = *args.dt;
  if (args.rate_hz) plan.integration.rate_hz = *args.rate_hz;
  if (!args.integrator.empty()) plan.integration.method = runtime::parse_integrator(args.integrator);
  runtime::validate_integration_options(plan.integration);
  runtime::Part shard;
  if (!args.shard.empty()) shard = runtime::parse_shard(args.shard);
  if (args.threads < 0) throw UserError("--threads must be at least 1");
  for (const std::string& c : controllers)
    plan.controllers.push_back(runtime::parse_sweep_controller(c));

  const Spec spec = load_spec(args.spec);
  plan.set = checked_set_values(spec, plan.set);
  for (const runtime::Axis& axis : plan.axes) check_axis_values(spec, axis);
  for (const Scenario& s : spec.scenarios)
    if (s.name == plan.scenario || (plan.scenario.empty() && spec.scenarios.size() == 1))
      for (const auto& [name, values] : s.hardware) {
        std::string text;
        for (double v : values) text += fmt::format("{}{}", text.empty() ? "" : ",", v);
        plan.scenario_hardware.push_back(name + "=" + text);
      }

  // The MPI world (if any) before the compile: every rank resolves the same
  // system, and the cache's lock builds it once.
  const std::unique_ptr<runtime::RankGroup> ranks = runtime::rank_group_from_environment();
  ResolvedSystem resolved;
  try {
    resolved = resolve_system(spec, std::cerr);
  } catch (const runtime::CompileError& e) {
    std::cerr << "idapbc: error: " << e.what();
    return 2;
  } catch (const runtime::LoadError& e) {
    std::cerr << "idapbc: error: " << e.what() << "\n";
    return 2;
  }
  if (!resolved.table) return resolved.status;
  const idapbc_system& system = *resolved.table;
  if (plan.controllers.empty()) {
    plan.controllers.push_back({runtime::Controller::Adaptive, system.default_law});
    plan.controllers.push_back({runtime::Controller::Standard, IDAPBC_LAW_PAPER});
  }
  for (int i = 0; i < system.n_prm; ++i)
    if (const Constant* c = find_constant(spec, system.prm_info[i].name); c && c->positive)
      plan.positive_prm.push_back(i);

  runtime::SweepOptions options;
  options.plan = plan;
  options.threads = args.threads;
  options.resume = args.resume;
  options.shard = shard;
  options.plot = !args.no_plot;
  options.progress = ::isatty(STDOUT_FILENO) == 1;
  options.ranks = ranks.get();
  options.out_dir = args.out_dir.empty()
                        ? fs::path("results") / system.name /
                              ("sweep-" + runtime::plan_hash(system, plan).substr(0, 8))
                        : fs::path(args.out_dir);
  return runtime::run_sweep(system, options, std::cout, std::cerr);
}

int sweep_merge(const SweepArgs& args) {
  std::vector<fs::path> dirs(args.merge_dirs.begin(), args.merge_dirs.end());
  return runtime::run_merge(dirs, args.out_dir, !args.no_plot, std::cout, std::cerr);
}

}  // namespace idapbc::cli
