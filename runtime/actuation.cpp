#include "actuation.hpp"

#include <algorithm>
#include <utility>

namespace idapbc::runtime {

Actuator::Actuator(int m, double period, int delay, std::vector<double> u_max,
                   std::vector<double> du_max)
    : period_(period),
      delay_(static_cast<std::size_t>(delay)),
      u_max_(std::move(u_max)),
      du_max_(std::move(du_max)),
      applied_(static_cast<std::size_t>(m), 0.0) {}

const std::vector<double>& Actuator::step(const std::vector<double>& command) {
  pending_.push_back(command);
  if (pending_.size() <= delay_) return applied_;  // nothing has arrived yet: hold 0
  std::vector<double> target = std::move(pending_.front());
  pending_.pop_front();
  for (std::size_t j = 0; j < applied_.size(); ++j) {
    double u = target[j];
    if (!u_max_.empty()) u = std::clamp(u, -u_max_[j], u_max_[j]);
    if (!du_max_.empty()) {
      const double step = du_max_[j] * period_;
      u = std::clamp(u, applied_[j] - step, applied_[j] + step);
    }
    applied_[j] = u;
  }
  return applied_;
}

}  // namespace idapbc::runtime
