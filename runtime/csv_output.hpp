// Trajectories as CSV files: one header line of column names, then one line
// per grid instant, numbers in shortest round-trip form.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "simulate.hpp"
#include "system_abi.h"
#include "trajectory.hpp"

namespace idapbc::runtime {

/// "adaptive.csv", or "adaptive.failed.csv" for a run that stopped before t_end.
std::string csv_file_name(Controller controller, bool failed);

/// Writes `header` and the rows of `trajectory`; throws std::runtime_error when
/// the file cannot be written.
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const Trajectory& trajectory);

/// Writes `run` into dir/csv_file_name(...) with the table's column names and
/// removes the other variant (failed or not) an earlier run may have left.
/// Returns the path written.
std::filesystem::path write_run_csv(const std::filesystem::path& dir, const idapbc_system& system,
                                    const RunResult& run);

}  // namespace idapbc::runtime
