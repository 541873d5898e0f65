// `idapbc simulate SPEC [--scenario NAME|--all] [--law paper|matched]
// [--controller adaptive|standard|both] [--set NAME=VALUE ...] [--rate HZ]
// [--rtol X --atol X] [--integrator METHOD] [--out DIR] [--no-plot]` (issue 4).
//
// The spec decides which code runs: a shipped system (its name is in the
// builtin registry and its spec hash equals the compiled table's) runs on the
// code compiled into idapbc; any other spec is verified, generated into the
// cache (runtime/shared_object.hpp), compiled into a shared object once, and
// loaded. The simulation itself is runtime::run_simulate.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "shared_object.hpp"
#include "simulate_command.hpp"
#include "spec/spec.hpp"
#include "system_abi.h"

namespace idapbc::cli {

struct SimulateArgs {
  std::string spec;
  std::string scenario;
  bool all = false;
  std::string law;               ///< empty: the spec's law
  std::string controller = "both";
  std::vector<std::string> set;  ///< NAME=VALUE
  double rate_hz = 0;            ///< 0: continuous control
  double rtol = 1e-9, atol = 1e-12;
  std::string integrator;        ///< empty: runtime::kDefaultIntegrator
  std::string out_dir;
  bool no_plot = false;
  bool force = false;  ///< run past the limits of runtime/run_budget.hpp
};

/// Registers the `simulate` subcommand on `app`, filling `args`.
CLI::App* add_simulate_command(CLI::App& app, SimulateArgs& args);

/// `--integrator METHOD` into `method`, for simulate and sweep; the name is
/// checked where it is used (runtime::parse_integrator: exit 2).
void add_integrator_option(CLI::App& cmd, std::string& method);

/// The system table a spec runs on, and the library holding it if it was
/// loaded from the cache.
struct ResolvedSystem {
  const idapbc_system* table = nullptr;
  std::unique_ptr<runtime::LoadedSystem> library;  ///< null for a shipped system
  std::string origin;  ///< "shipped", "cache" (reused) or "compiled" (built now)
  int status = 0;      ///< non-zero: the design failed its checks (1); table is null
};

/// Finds or builds the table of the spec at `spec_path`. Notes (which code is
/// used, where the cache is) go to `err`. Throws InputError for a spec that
/// does not load, runtime::CompileError / LoadError when the cached build
/// fails.
ResolvedSystem resolve_system(const std::string& spec_path, std::ostream& err);
/// The same for a spec already loaded.
ResolvedSystem resolve_system(const Spec& spec, std::ostream& err);

/// Runs the subcommand: 0 every run reached its end, 1 a run failed or the
/// design fails its checks, 2 bad input (one line on stderr).
int simulate(const SimulateArgs& args);

}  // namespace idapbc::cli
