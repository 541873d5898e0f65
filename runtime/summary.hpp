// What a simulation reports: summary.json per scenario, summary.md across
// scenarios beside the paper's claims, and one line per run for the terminal.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "simulate.hpp"
#include "system_abi.h"

namespace idapbc::runtime {

/// summary.json of one scenario: the system, the setup after overrides, the
/// integration options, the claims, and for each controller its status
/// ("ok" or "failed" with the reason), CSV file and metrics. Values that do
/// not exist (a coordinate that never settles) are null.
nlohmann::json summary_json(const idapbc_system& system, const ScenarioRuns& runs);

/// summary.md of several scenarios: one table row per scenario and controller
/// with the main metrics and the scenario's claims about that controller
/// (claims that start with "adaptive:" or "standard:" go to that row, others
/// to every row), then the failures in full.
std::string summary_markdown(const idapbc_system& system,
                             const std::vector<ScenarioRuns>& scenarios);

/// One line for the terminal, e.g.
/// "case1 adaptive (paper law): ok, 10001 rows in 17.2 ms; 2% settling q1 73.6 s, ..."
std::string run_summary_line(const idapbc_system& system, const ScenarioRuns& runs,
                             const RunResult& run);

}  // namespace idapbc::runtime
