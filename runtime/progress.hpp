// A progress line on a terminal for runs that take more than a few seconds:
// "case1 adaptive: t = 35 of 100 s (35%), 12 s so far, about 22 s left",
// redrawn in place and cleared at the end. Nothing is printed for a short
// run or when `enabled` is false (stderr is not a terminal).
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace idapbc::runtime {

/// How often a progress line is redrawn on a terminal.
inline constexpr auto kProgressRedraw = std::chrono::milliseconds(500);

class ProgressLine {
 public:
  /// Seconds of wall time before the line first appears.
  static constexpr double kDelaySeconds = 2;

  ProgressLine(std::ostream& out, bool enabled, std::string label, double t_end);
  /// Clears the line if it was shown.
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// The simulated time now. Cheap: the clock is read every 64 calls.
  void update(double t);

 private:
  using Clock = std::chrono::steady_clock;

  std::ostream& out_;
  bool enabled_;
  std::string label_;
  double t_end_;
  Clock::time_point start_, next_draw_;
  unsigned calls_ = 0;
  bool shown_ = false;
};

}  // namespace idapbc::runtime
