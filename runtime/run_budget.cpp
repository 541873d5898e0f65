#include "run_budget.hpp"

#include <fmt/format.h>

#include <cmath>

#include "trajectory.hpp"

namespace idapbc::runtime {

WorkEstimate estimate_work(const idapbc_system& system, const std::vector<RunSetup>& setups,
                           int runs_per_setup, const IntegrationOptions& options) {
  WorkEstimate w;
  for (const RunSetup& setup : setups) {
    const bool firmware = setup.hardware.firmware();
    const double width = RowLayout(system, firmware).width();
    const double rate_hz = run_integration(options, setup).rate_hz;
    // A firmware run comes with its exact-loop run.
    const int runs = firmware ? 2 * runs_per_setup : runs_per_setup;
    // Doubles, not OutputGrid: t_end = 1e300 must not overflow the count.
    const double rows = std::floor(setup.t_end / options.dt) + 2;
    w.output_rows += runs * rows;
    w.csv_bytes += runs * rows * width * kBytesPerValue;
    if (rate_hz > 0) w.controller_samples += runs * (std::ceil(setup.t_end * rate_hz) + 1);
  }
  return w;
}

std::string budget_problem(const WorkEstimate& w) {
  if (w.csv_bytes <= kMaxCsvBytes && w.controller_samples <= kMaxControllerSamples) return {};
  return fmt::format(
      "this simulation is too large: about {:.3g} output rows ({:.3g} MB of CSV) and {:.3g} "
      "controller samples, past the limits of {:.3g} MB of CSV and {:.3g} samples; shorten "
      "t_end, lower --rate, or pass --force to run it anyway",
      w.output_rows, w.csv_bytes / 1e6, w.controller_samples, kMaxCsvBytes / 1e6,
      kMaxControllerSamples);
}

}  // namespace idapbc::runtime
