// The runs of a sweep plan, each with a stable index: the product axes in
// plan order (the first varies slowest), then the sample index, then the
// controller (fastest, so that the controllers of one point are neighbours).
// A run's values depend on its index alone, the random draws included
// (counter-based: a hash of the seed, the axis and the sample index, never a
// shared generator), so any thread, rank or shard computes the same run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sweep_plan.hpp"

namespace idapbc::runtime {

/// Where one run sits in its plan.
struct RunPoint {
  std::size_t index = 0;
  std::vector<double> values;  ///< the value of each plan axis, draws included
  std::vector<int> positions;  ///< index along each axis (the sample index for a sampled one)
  int sample = -1;             ///< -1 without sampled axes
  int controller = 0;          ///< index in plan.controllers
};

/// A number in [0, 1) from (seed, axis, sample): splitmix64 of the three.
double uniform_draw(std::uint64_t seed, int axis, int sample);
/// A standard normal number from (seed, axis, sample), by Box-Muller from
/// two uniform draws.
double normal_draw(std::uint64_t seed, int axis, int sample);

class RunEnumeration {
 public:
  explicit RunEnumeration(const SweepPlan& plan);

  /// Number of runs: product of the product axes' sizes, times max(samples,
  /// 1), times the controllers. Throws UserError past 1e9 runs.
  std::size_t size() const { return size_; }
  RunPoint point(std::size_t index) const;

 private:
  const SweepPlan& plan_;
  std::size_t size_ = 1;
};

/// The setup of a run: `base` (plan_base_setup) with the run's values given
/// as `--set` assignments (a vector's entries in one assignment per vector)
/// and its controller's law; entries of the initial momentum "p0[i]" last,
/// as q_dot0 = M(q0)^-1 p0 (the other entries of p0 those of M(q0) q_dot0). Throws UserError when apply_overrides or
/// validate_setup refuses it, or a parameter declared positive is not.
RunSetup run_setup(const idapbc_system& system, const SweepPlan& plan, const RunSetup& base,
                   const RunPoint& point);

}  // namespace idapbc::runtime
