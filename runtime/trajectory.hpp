// A simulated run sampled on the output grid: one row per instant, the
// columns of the CSV file.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "system_abi.h"

namespace idapbc::runtime {

/// Where each quantity sits in a trajectory row, in CSV order:
/// t, q (n), q_dot (n), p (n), u (m), beta_hat (k), H_d, H_d_star, y_d (m),
/// dHd_star_dt_measured, dHd_star_dt_predicted; with the firmware loop
/// (firmware.hpp) then what the firmware saw: q_meas (n), q_dot_est (n),
/// q_ddot_est (n), the plant's true q_ddot (n) and the command u_cmd (m)
/// before delay, saturation and rate limit.
class RowLayout {
 public:
  RowLayout(int n, int m, int k, bool firmware = false)
      : n_(n), m_(m), k_(k), firmware_(firmware) {}
  /// The layout for `system`'s sizes.
  explicit RowLayout(const idapbc_system& system, bool firmware = false)
      : RowLayout(system.n, system.m, system.k, firmware) {}

  int n() const { return n_; }
  int m() const { return m_; }
  int k() const { return k_; }

  int t() const { return 0; }
  int q(int i) const { return 1 + i; }
  int q_dot(int i) const { return 1 + n_ + i; }
  int p(int i) const { return 1 + 2 * n_ + i; }
  int u(int j) const { return 1 + 3 * n_ + j; }
  int beta_hat(int i) const { return 1 + 3 * n_ + m_ + i; }
  int H_d() const { return 1 + 3 * n_ + m_ + k_; }
  int H_d_star() const { return H_d() + 1; }
  int y_d(int j) const { return H_d() + 2 + j; }
  int dHd_star_dt_measured() const { return H_d() + 2 + m_; }
  int dHd_star_dt_predicted() const { return H_d() + 3 + m_; }
  bool firmware() const { return firmware_; }
  int q_meas(int i) const { return H_d() + 4 + m_ + i; }
  int q_dot_est(int i) const { return q_meas(n_ + i); }
  int q_ddot_est(int i) const { return q_meas(2 * n_ + i); }
  int q_ddot(int i) const { return q_meas(3 * n_ + i); }
  int u_cmd(int j) const { return q_meas(4 * n_ + j); }
  /// Number of columns.
  int width() const { return H_d() + 4 + m_ + (firmware_ ? 4 * n_ + m_ : 0); }

  /// Column names: coordinates by their table names (q1, q1_dot), momenta and
  /// passive outputs by index (p1, y_d1), inputs by name, estimates as
  /// <uncertain name>_hat; the firmware's as <q>_meas, <q>_dot_est,
  /// <q>_ddot_est, <q>_ddot, <u>_cmd.
  std::vector<std::string> column_names(const idapbc_system& system) const;

 private:
  int n_, m_, k_;
  bool firmware_;
};

/// Where the rows of a run go as they are computed: kept in memory
/// (Trajectory), written to a CSV file, folded into metrics. A long run never
/// has to hold its rows.
class RowSink {
 public:
  virtual ~RowSink() = default;
  /// One complete row (the layout's width() values), in time order.
  virtual void add(const double* row) = 0;
};

/// Rows of doubles in a RowLayout, stored row-major.
class Trajectory : public RowSink {
 public:
  explicit Trajectory(RowLayout layout) : layout_(layout) {}

  /// Appends a copy of `row`.
  void add(const double* row) override;

  const RowLayout& layout() const { return layout_; }
  std::size_t rows() const { return values_.size() / layout_.width(); }
  bool empty() const { return values_.empty(); }

  /// The value in `row`, `column`.
  double operator()(std::size_t row, int column) const {
    return values_[row * layout_.width() + column];
  }
  /// One column as a vector (e.g. layout().q(0) for a time series of q1).
  std::vector<double> column(int column) const;
  /// The values of `row` (width() of them).
  const double* row(std::size_t row) const { return values_.data() + row * layout_.width(); }

  /// Appends a row of zeros and returns where to write it.
  double* append_row();
  /// Drops the last row (one whose values could not be completed).
  void pop_row();
  void reserve(std::size_t rows) { values_.reserve(rows * layout_.width()); }

 private:
  RowLayout layout_;
  std::vector<double> values_;
};

}  // namespace idapbc::runtime
