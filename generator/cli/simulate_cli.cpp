#include "cli/simulate_cli.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <utility>

#include "builtin_systems.hpp"
#include "check/report_format.hpp"
#include "cli/option_text.hpp"
#include "cli/set_option.hpp"
#include "codegen/generate.hpp"
#include "emit/atomic_files.hpp"
#include "object_cache.hpp"
#include "spec/diagnostics.hpp"
#include "spec/exact_number.hpp"
#include "spec/set_values.hpp"
#include "user_error.hpp"
#include "spec/spec_loader.hpp"

namespace idapbc::cli {

namespace fs = std::filesystem;

namespace {

const idapbc_system* shipped_system(const std::string& name) {
  for (idapbc_system_fn entry : builtin_systems())
    if (const idapbc_system* table = entry(); table && name == table->name) return table;
  return nullptr;
}

// A cached object is reused only if its bytes are the ones built (its
// manifest) and it really is this spec's build.
std::unique_ptr<runtime::LoadedSystem> try_cached(const fs::path& so, const Spec& spec,
                                                  const std::string& hash, std::string& problem) {
  auto library = runtime::load_verified(so, problem);
  if (!library) return nullptr;
  const idapbc_system& t = library->table();
  if (spec.name == t.name && hash == t.spec_hash && std::string(IDAPBC_VERSION) == t.generator_version)
    return library;
  problem = "is not the build of this spec";
  return nullptr;
}

runtime::IntegrationOptions integration_options(const SimulateArgs& args) {
  runtime::IntegrationOptions o;
  o.rtol = args.rtol;
  o.atol = args.atol;
  o.rate_hz = args.rate_hz;
  if (!args.integrator.empty()) o.method = runtime::parse_integrator(args.integrator);
  return o;
}

}  // namespace

void add_integrator_option(CLI::App& cmd, std::string& method) {
  // Checked by runtime::parse_integrator (exit 2), the one list of methods.
  cmd.add_option("--integrator", method,
                 fmt::format("Integration method: {} (default {}; docs/codegen.md, "
                             "\"Integrators\")",
                             runtime::integrator_names(),
                             runtime::integrator_name(runtime::kDefaultIntegrator)));
}

CLI::App* add_simulate_command(CLI::App& app, SimulateArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Simulate the closed loop on the true plant: adaptive and standard IDA-PBC, "
                  "with CSV, a summary and plots");
  cmd->add_option("SPEC", args.spec, "System spec (TOML)")->required();
  CLI::Option* scenario =
      cmd->add_option("--scenario", args.scenario, "Scenario to run (default: the only one)");
  CLI::Option* all = cmd->add_flag("--all", args.all,
                                   "Run every scenario and write results/<system>/summary.md");
  scenario->excludes(all);
  cmd->add_option("--law", args.law, "Adaptive law (default: the spec's)")
      ->check(CLI::IsMember({"paper", "matched"}));
  cmd->add_option("--controller", args.controller, "adaptive, standard or both (default)")
      ->check(CLI::IsMember({"adaptive", "standard", "both"}));
  cmd->add_option("--set", args.set,
                  "NAME=VALUE: override a parameter, gain, gamma, q0, q_dot0, beta_hat0, "
                  "beta_true or t_end, or a hardware setting: rate, encoder_counts, "
                  "encoder_range, noise, noise_seed, filter_cutoff, delay_samples, u_max, du_max "
                  "(docs/hardware.md) (vectors comma-separated); repeatable")
      // One value per --set, so that `--set kv=5 SPEC` leaves SPEC alone.
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--rate", args.rate_hz,
                  "Sampled-data controller at HZ with zero-order hold (default: continuous)")
      ->check(decimal_validator());
  cmd->add_option("--rtol", args.rtol, "Relative tolerance of the integrator (default 1e-9)")
      ->check(decimal_validator());
  cmd->add_option("--atol", args.atol, "Absolute tolerance of the integrator (default 1e-12)")
      ->check(decimal_validator());
  add_integrator_option(*cmd, args.integrator);
  cmd->add_option("--out", args.out_dir,
                  "Output directory (default results/<system>/<scenario>; with --all "
                  "results/<system>)");
  cmd->add_flag("--no-plot", args.no_plot, "Do not run gnuplot");
  cmd->add_flag("--force", args.force,
                "Run even when the estimated work is past the limits (256 MB of CSV, 1e8 "
                "controller samples)");
  return cmd;
}

ResolvedSystem resolve_system(const std::string& spec_path, std::ostream& err) {
  return resolve_system(load_spec(spec_path), err);
}

ResolvedSystem resolve_system(const Spec& spec, std::ostream& err) {
  const std::string& spec_path = spec.path;
  const std::string hash = spec_hash(spec.text);
  ResolvedSystem resolved;

  if (const idapbc_system* table = shipped_system(spec.name)) {
    if (hash == table->spec_hash) {
      resolved.table = table;
      resolved.origin = "shipped";
      return resolved;
    }
    err << fmt::format(
        "idapbc: note: {} differs from the shipped {} (spec hash {} vs {}); running it from the "
        "cache instead\n",
        spec_path, spec.name, hash, table->spec_hash);
  }

  const fs::path entry = runtime::cache_entry(runtime::cache_root(), spec.name, hash,
                                              IDAPBC_VERSION, runtime::current_build_key());
  const fs::path so = runtime::shared_object_path(entry, spec.name);
  const auto use_cached = [&](std::unique_ptr<runtime::LoadedSystem> library) {
    err << fmt::format("idapbc: using the cached build {}\n", so.string());
    resolved.table = &library->table();
    resolved.library = std::move(library);
    resolved.origin = "cache";
  };
  std::string problem;
  if (auto library = try_cached(so, spec, hash, problem)) {
    use_cached(std::move(library));
    return resolved;
  }

  std::error_code ec;
  fs::create_directories(entry, ec);
  if (ec)
    throw runtime::LoadError(
        fmt::format("cannot create the cache folder {}: {}", entry.string(), ec.message()));
  // Another run may be building this entry: wait for it, then look again.
  const runtime::EntryLock lock(entry, &err);
  if (auto library = try_cached(so, spec, hash, problem)) {
    use_cached(std::move(library));
    return resolved;
  }
  if (!problem.empty())
    err << fmt::format("idapbc: note: the cached build {} {}; rebuilding\n", so.string(), problem);
  runtime::remove_entry_temporaries(entry);

  const Verification v = verify(spec);
  if (!v.report.passed()) {
    err << format_report_text(v.report);
    err << fmt::format("idapbc: {}: the design fails its checks; nothing simulated\n", spec_path);
    resolved.status = 1;
    return resolved;
  }
  std::vector<std::pair<std::string, std::string>> files;
  for (const GeneratedFile& f : generate_files(spec, v)) files.emplace_back(f.name, f.text);
  write_files_atomically(entry.string(), files);

  err << fmt::format("idapbc: compiling {} into {} ...\n", spec.name, so.string());
  const auto start = std::chrono::steady_clock::now();
  runtime::compile_system(entry, spec.name);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  runtime::write_manifest(so);
  auto library = runtime::load_verified(so, problem);
  if (!library) throw runtime::LoadError(fmt::format("the object just built, {}, {}", so.string(), problem));
  if (hash != library->table().spec_hash)
    throw runtime::LoadError(fmt::format("{} holds spec hash {}, expected {}", so.string(),
                                         library->table().spec_hash, hash));
  err << fmt::format("idapbc: compiled in {:.1f} s; later runs of this spec reuse it\n", seconds);
  resolved.table = &library->table();
  resolved.library = std::move(library);
  resolved.origin = "compiled";
  return resolved;
}

int simulate(const SimulateArgs& args) {
  runtime::SimulateOptions options;
  options.scenario = args.scenario;
  options.all = args.all;
  if (!args.law.empty()) options.law = runtime::parse_law(args.law);
  options.controllers = runtime::parse_controller_selection(args.controller);
  options.integration = integration_options(args);
  options.out_dir = args.out_dir;
  options.plot = !args.no_plot;
  options.force = args.force;
  options.progress = ::isatty(STDERR_FILENO) == 1;
  // Options are checked before any compile: a typo should not cost one.
  runtime::validate_integration_options(options.integration);
  const Spec spec = load_spec(args.spec);
  options.set = checked_set_values(spec, args.set);
  for (const std::string& assignment : options.set)
    if (assignment.rfind("rate=", 0) == 0 && !find_constant(spec, "rate") && args.rate_hz > 0)
      throw runtime::UserError(fmt::format(
          "--rate and --set '{}' both give the sample rate; give one of them", assignment));
  // A scenario's hardware keys, for the runtime to apply before --set.
  for (const Scenario& s : spec.scenarios)
    for (const auto& [name, values] : s.hardware) {
      std::string text;
      for (double v : values) text += fmt::format("{}{}", text.empty() ? "" : ",", v);
      options.scenario_hardware[s.name].push_back(name + "=" + text);
    }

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
  return runtime::run_simulate(*resolved.table, options, std::cout, std::cerr);
}

}  // namespace idapbc::cli
