#include "progress.hpp"

#include <fmt/format.h>

#include <utility>

namespace idapbc::runtime {

ProgressLine::ProgressLine(std::ostream& out, bool enabled, std::string label, double t_end)
    : out_(out), enabled_(enabled), label_(std::move(label)), t_end_(t_end), start_(Clock::now()),
      next_draw_(start_ + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(kDelaySeconds))) {}

ProgressLine::~ProgressLine() {
  if (shown_) out_ << "\r\033[K" << std::flush;  // erase the line
}

void ProgressLine::update(double t) {
  if (!enabled_ || (++calls_ & 63u) != 0) return;
  const Clock::time_point now = Clock::now();
  if (now < next_draw_) return;
  next_draw_ = now + kProgressRedraw;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double share = t_end_ > 0 ? t / t_end_ : 0;
  std::string left;
  if (share > 0.001) left = fmt::format(", about {:.0f} s left", elapsed * (1 - share) / share);
  out_ << fmt::format("\r\033[K{}: t = {:.4g} of {:.4g} s ({:.0f}%), {:.0f} s so far{}", label_, t,
                      t_end_, 100 * share, elapsed, left)
       << std::flush;
  shown_ = true;
}

}  // namespace idapbc::runtime
