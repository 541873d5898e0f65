// How a controller's command reaches the plant on hardware: computed one or
// more samples late (computation delay), clipped to the actuator's range
// (saturation) and slewed at most so fast (rate limit).
#pragma once

#include <deque>
#include <vector>

namespace idapbc::runtime {

/// The actuator of m inputs, stepped once per sample of period T. The
/// applied value starts at 0 (the actuator at rest at t = 0).
class Actuator {
 public:
  /// `delay`: samples between computing a command and applying it; `u_max`,
  /// `du_max`: m bounds each, or empty for none.
  Actuator(int m, double period, int delay, std::vector<double> u_max, std::vector<double> du_max);

  /// Takes the command computed at this sample and returns what the actuator
  /// applies until the next one: the command of `delay` samples ago (0 before
  /// the first arrives), saturated to |u_j| <= u_max_j, then moved from the
  /// value applied before by at most du_max_j T. Both bounds hold for every
  /// applied value, since the value before was within u_max too.
  const std::vector<double>& step(const std::vector<double>& command);

  const std::vector<double>& applied() const { return applied_; }

 private:
  double period_;
  std::size_t delay_;
  std::vector<double> u_max_, du_max_;
  std::deque<std::vector<double>> pending_;
  std::vector<double> applied_;
};

}  // namespace idapbc::runtime
