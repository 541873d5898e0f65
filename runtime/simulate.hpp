// One scenario of a system simulated under one or both controllers.
#pragma once

#include <string>
#include <vector>

#include "integrate.hpp"
#include "metrics.hpp"
#include "run_setup.hpp"
#include "system_abi.h"

namespace idapbc::runtime {

/// One controller's run: its trajectory, how it ended, and its metrics.
struct RunResult {
  Controller controller;
  Integration integration;
  RunMetrics metrics;
  bool firmware = false;   ///< run with the firmware loop (the setup's hardware settings)
  bool reference = false;  ///< the exact-loop run beside a firmware run
};

/// A scenario as simulated: the setup after overrides and each run.
struct ScenarioRuns {
  RunSetup setup;
  IntegrationOptions integration;
  std::vector<std::string> overrides;  ///< the --set assignments applied
  std::vector<RunResult> runs;         ///< adaptive first when both
  /// With the firmware loop: the same controllers on the exact loop (same
  /// rate; exact state, loop solved, no limits), in the order of `runs`.
  std::vector<RunResult> exact_runs;
};

/// `setup` with its hardware settings dropped but the sample rate: the exact
/// loop a firmware run is compared with.
RunSetup exact_loop_setup(const RunSetup& setup);

/// Integrates `controller` on `setup` and computes the run's metrics against
/// the table's q_star. Never throws for a run that fails midway (see
/// integrate()); throws UserError for an invalid setup or options.
/// The rate is run_integration(options, setup)'s.
RunResult simulate(const idapbc_system& system, const RunSetup& setup, Controller controller,
                   const IntegrationOptions& options);

/// The same without keeping the rows: each goes to `sink` (e.g. a CsvWriter)
/// while the metrics are folded in as they come, so memory does not grow
/// with t_end. The result's trajectory is empty; integration.rows counts.
RunResult simulate(const idapbc_system& system, const RunSetup& setup, Controller controller,
                   const IntegrationOptions& options, RowSink& sink,
                   const ProgressCallback& progress = {});

}  // namespace idapbc::runtime
