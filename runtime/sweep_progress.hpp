// A sweep's progress on a terminal: "[#########.......] 120/441 runs,
// 35.2 runs/s, about 9 s left", redrawn in place at most twice a second and
// cleared at the end. Off the terminal nothing is drawn (the command prints
// one summary line when it is done).
#pragma once

#include <chrono>
#include <cstddef>
#include <ostream>

namespace idapbc::runtime {

class SweepProgress {
 public:
  /// `total` runs to do in this process, `enabled`: `out` is a terminal.
  SweepProgress(std::ostream& out, bool enabled, std::size_t total);
  /// Clears the bar if it was drawn.
  ~SweepProgress();
  SweepProgress(const SweepProgress&) = delete;
  SweepProgress& operator=(const SweepProgress&) = delete;

  /// One more run done (called from one thread at a time).
  void tick();
  std::size_t done() const { return done_; }
  /// Seconds since construction.
  double elapsed() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  bool enabled_;
  std::size_t total_, done_ = 0;
  Clock::time_point start_, next_draw_;
  bool shown_ = false;
};

}  // namespace idapbc::runtime
