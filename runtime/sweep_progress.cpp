#include "sweep_progress.hpp"

#include <fmt/format.h>

#include <string>

#include "progress.hpp"

namespace idapbc::runtime {

namespace {

constexpr int kBarWidth = 30;

}  // namespace

SweepProgress::SweepProgress(std::ostream& out, bool enabled, std::size_t total)
    : out_(out), enabled_(enabled), total_(total), start_(Clock::now()), next_draw_(start_) {}

SweepProgress::~SweepProgress() {
  if (shown_) out_ << "\r\033[K" << std::flush;
}

double SweepProgress::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void SweepProgress::tick() {
  ++done_;
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (now < next_draw_ && done_ != total_) return;
  next_draw_ = now + kProgressRedraw;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = seconds > 0 ? static_cast<double>(done_) / seconds : 0;
  const double share = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1;
  const int filled = static_cast<int>(share * kBarWidth);
  std::string left;
  if (rate > 0)
    left = fmt::format(", about {:.0f} s left", static_cast<double>(total_ - done_) / rate);
  out_ << fmt::format("\r\033[K[{}{}] {}/{} runs, {:.1f} runs/s{}", std::string(filled, '#'),
                      std::string(kBarWidth - filled, '.'), done_, total_, rate, left)
       << std::flush;
  shown_ = true;
}

}  // namespace idapbc::runtime
