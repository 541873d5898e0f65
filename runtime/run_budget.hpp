// How much a `simulate` command will compute and write, estimated before it
// starts, and the limits past which it must be asked for with --force: a
// mistyped --rate or t_end should be refused in a second, not run for a day
// or fill the disk (README, "Limits").
#pragma once

#include <string>
#include <vector>

#include "integrate.hpp"
#include "run_setup.hpp"
#include "system_abi.h"

namespace idapbc::runtime {

/// Totals over every run of the command.
struct WorkEstimate {
  double output_rows = 0;         ///< rows of all CSV files
  double controller_samples = 0;  ///< sampled-data controller evaluations (--rate)
  double csv_bytes = 0;           ///< size of all CSV files
};

/// Largest CSV output of one command without --force (256 MiB: about 800 000
/// rows of ball and beam, t_end = 4000 s for both controllers).
inline constexpr double kMaxCsvBytes = 256.0 * 1024 * 1024;
/// Most controller samples of one command without --force (about 80 s of
/// ball and beam at --rate 1e6).
inline constexpr double kMaxControllerSamples = 1e8;
/// Bytes per CSV value assumed by the estimate (shortest round-trip doubles
/// and a comma; ball and beam's case 1 measures 19.8).
inline constexpr double kBytesPerValue = 20;

/// The work of running `runs_per_setup` controllers on each setup (twice on a
/// setup with the firmware loop: it also runs the exact loop), each at its
/// run_integration rate.
WorkEstimate estimate_work(const idapbc_system& system, const std::vector<RunSetup>& setups,
                           int runs_per_setup, const IntegrationOptions& options);

/// Why `estimate` is past the limits ("" when it is not), with the figures.
std::string budget_problem(const WorkEstimate& estimate);

}  // namespace idapbc::runtime
