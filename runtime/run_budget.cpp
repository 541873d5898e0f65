#include "run_budget.hpp"

#include <fmt/format.h>

#include <cmath>

#include "trajectory.hpp"

namespace idapbc::runtime {

WorkEstimate estimate_work(const idapbc_system& system, const std::vector<RunSetup>& setups,
                           int runs_per_setup, const IntegrationOptions& options) {
  WorkEstimate w;
  const double width = RowLayout(system).width();
  for (const RunSetup& setup : setups) {
    // Doubles, not OutputGrid: t_end = 1e300 must not overflow the count.
    const double rows = std::floor(setup.t_end / options.dt) + 2;
    w.output_rows += runs_per_setup * rows;
    w.csv_bytes += runs_per_setup * rows * width * kBytesPerValue;
    if (options.rate_hz > 0)
      w.controller_samples += runs_per_setup * (std::ceil(setup.t_end * options.rate_hz) + 1);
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
