// `idapbc simulate`: the whole flow from options to CSV files, summaries and
// figures. The command line fills SimulateOptions and calls run_simulate.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "integrate.hpp"
#include "simulate.hpp"
#include "system_abi.h"

namespace idapbc::runtime {

/// Which controllers to simulate.
enum class ControllerSelection { Both, Adaptive, Standard };

/// Everything `idapbc simulate` can be told.
struct SimulateOptions {
  std::string scenario;  ///< a scenario name; empty: the system's only scenario
  bool all = false;      ///< every scenario, plus <out_dir>/summary.md
  std::optional<int> law;  ///< IDAPBC_LAW_PAPER or _MATCHED; default: the system's default_law
  ControllerSelection controllers = ControllerSelection::Both;
  std::vector<std::string> set;    ///< "NAME=VALUE" overrides (see apply_overrides)
  /// A scenario's own hardware settings (its keys in the spec) as "NAME=VALUE",
  /// by scenario name; applied before `set`, which overrides them.
  std::map<std::string, std::vector<std::string>> scenario_hardware;
  IntegrationOptions integration;  ///< rtol, atol, output step dt, rate_hz (0: continuous)
  /// One scenario: its output folder (default results/<system>/<scenario>).
  /// With `all`: the folder holding one folder per scenario and summary.md
  /// (default results/<system>).
  std::string out_dir;
  bool plot = true;  ///< run gnuplot (false: --no-plot)
  bool force = false;     ///< run even past the limits of run_budget.hpp (--force)
  bool progress = false;  ///< show a progress line on `err` for long runs (a terminal)
};

/// "paper" -> IDAPBC_LAW_PAPER, "matched" -> IDAPBC_LAW_MATCHED; throws
/// UserError otherwise.
int parse_law(const std::string& name);

/// "both", "adaptive" or "standard"; throws UserError otherwise.
ControllerSelection parse_controller_selection(const std::string& name);

/// Simulates the selected controllers on scenario `index` with the options'
/// law, overrides and integration options, and with the firmware loop also
/// each on the exact loop (exact_runs). Throws UserError for bad
/// overrides or options.
ScenarioRuns simulate_scenario(const idapbc_system& system, int index,
                               const SimulateOptions& options);

/// Runs `idapbc simulate`: for each selected scenario, writes
/// <dir>/{adaptive,standard}.csv (".failed.csv" for a run that stopped),
/// <dir>/summary.json and, unless plot is off, the figures with their gnuplot
/// scripts; with `all`, also summary.md. With hardware settings that run the
/// firmware loop, each controller also runs on the exact loop at the same
/// rate, into <dir>/{adaptive,standard}.exact.csv, reported beside it. Rows are streamed to the CSV files
/// (memory does not grow with t_end) inside a fresh folder that replaces
/// <dir> once complete (result_dir.hpp). Prints one summary per run on `out`
/// and warnings (and progress) on `err`. Returns 0 when every run reached
/// t_end, 1 otherwise. Throws UserError for bad options, an
/// output folder holding other files, or work past the limits of
/// run_budget.hpp without `force` (all before anything is written), and
/// UserError when an output file cannot be written.
int run_simulate(const idapbc_system& system, const SimulateOptions& options, std::ostream& out,
                 std::ostream& err);

}  // namespace idapbc::runtime
