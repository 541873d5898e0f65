#include "trajectory.hpp"

#include <fmt/format.h>

namespace idapbc::runtime {

std::vector<std::string> RowLayout::column_names(const idapbc_system& system) const {
  std::vector<std::string> names(width());
  names[t()] = "t";
  for (int i = 0; i < n_; ++i) {
    names[q(i)] = system.coordinates[i].name;
    names[q_dot(i)] = fmt::format("{}_dot", system.coordinates[i].name);
    names[p(i)] = fmt::format("p{}", i + 1);
  }
  for (int j = 0; j < m_; ++j) {
    names[u(j)] = system.inputs[j].name;
    names[y_d(j)] = fmt::format("y_d{}", j + 1);
  }
  for (int i = 0; i < k_; ++i) names[beta_hat(i)] = fmt::format("{}_hat", system.uncertain[i].name);
  names[H_d()] = "H_d";
  names[H_d_star()] = "H_d_star";
  names[dHd_star_dt_measured()] = "dHd_star_dt_measured";
  names[dHd_star_dt_predicted()] = "dHd_star_dt_predicted";
  if (firmware_) {
    for (int i = 0; i < n_; ++i) {
      const std::string q = system.coordinates[i].name;
      names[q_meas(i)] = q + "_meas";
      names[q_dot_est(i)] = q + "_dot_est";
      names[q_ddot_est(i)] = q + "_ddot_est";
      names[q_ddot(i)] = q + "_ddot";
    }
    for (int j = 0; j < m_; ++j) names[u_cmd(j)] = std::string(system.inputs[j].name) + "_cmd";
  }
  return names;
}

std::vector<double> Trajectory::column(int column) const {
  std::vector<double> values(rows());
  for (std::size_t r = 0; r < values.size(); ++r) values[r] = (*this)(r, column);
  return values;
}

void Trajectory::add(const double* row) { values_.insert(values_.end(), row, row + layout_.width()); }

double* Trajectory::append_row() {
  values_.resize(values_.size() + layout_.width(), 0.0);
  return values_.data() + values_.size() - layout_.width();
}

void Trajectory::pop_row() {
  if (!empty()) values_.resize(values_.size() - layout_.width());
}

}  // namespace idapbc::runtime
