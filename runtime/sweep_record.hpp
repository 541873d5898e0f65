// One row of a sweep's runs.csv: the run's index, controller and axis
// values, its outcome and the metrics `simulate` computes. A row is a pure
// function of the plan and the run index (no wall time), printed in
// shortest round-trip form, so the file is the same byte for byte however
// the runs were scheduled; it also reads back exactly (resume, merge).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sweep_outcome.hpp"

namespace idapbc::runtime {

/// The columns of a sweep's rows.
struct RecordLayout {
  std::vector<std::string> axes;         ///< axis names, in plan order
  bool samples = false;                  ///< a "sample" column
  std::vector<std::string> coordinates;  ///< n
  std::vector<std::string> inputs;       ///< m

  /// run, controller, the axes, [sample], outcome, t_outcome, settling_time,
  /// settling_<q>..., final_error, peak_abs_<u>..., integral_square_<u>...,
  /// max_dHd_star_dt, H_d0, in_certified, reason.
  std::vector<std::string> header() const;
};

struct RunRecord {
  std::size_t index = 0;
  std::string controller;      ///< standard, paper, matched
  std::vector<double> values;  ///< per axis
  int sample = -1;
  Outcome outcome = Outcome::Error;
  double t_outcome = 0;          ///< classify_run's time
  double settling_time = 0;      ///< latest 2% settling of the coordinates (NaN: one never settles)
  std::vector<double> settling;  ///< per coordinate
  double final_error = 0;        ///< |q(T) - q*|
  std::vector<double> peak_abs_u;         ///< per input
  std::vector<double> integral_square_u;  ///< per input
  double max_dHd_star_dt = 0;
  double H_d0 = 0;  ///< H_d at the initial state, with the run's parameters
  /// 1: the certified estimate contains the initial state of this standard
  /// run on the nominal plant; 0: it does not; -1: the certificate says
  /// nothing about this run (adaptive, beta_true != 0, other parameters).
  int in_certified = -1;
  std::string reason;  ///< why it failed; empty otherwise
};

/// One CSV line, ending in '\n'. NaN is an empty field; the reason is quoted.
std::string format_record(const RecordLayout& layout, const RunRecord& record);

/// The inverse of format_record (without the '\n'); throws
/// std::invalid_argument for a line that is not one of `layout`'s rows.
RunRecord parse_record(const RecordLayout& layout, const std::string& line);

}  // namespace idapbc::runtime
