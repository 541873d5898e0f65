// A sweep's figures with gnuplot, from sweep.json and the rows alone:
//  - over the plane of the first two product axes with two or more values
//    (the other axes at their first value, the first sample), one heat map
//    per controller: converged points colored by settling time, the others
//    gray by outcome ("basin_<controller>" when the plane is two entries of
//    q0, with the certified set {H_d < c} drawn on it; else "map_<controller>");
//  - "adaptive_minus_standard_<law>": the settling-time difference where
//    both converged, and where only one of them did;
//  - histograms per controller of the settling time of the converged runs
//    ("settling_time_histogram") and of each peak |u| of the completed runs
//    ("peak_abs_<u>_histogram").
// Every text that comes from the spec or the plan reaches gnuplot through
// gnuplot_string. pngcairo, 900 x 700 for maps and 900 x 540 for histograms.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "plots.hpp"
#include "sweep_record.hpp"
#include "sweep_store.hpp"

namespace idapbc::runtime {

/// The figures and the data files they read (name -> text), written into
/// the result folder before gnuplot runs.
struct SweepFigures {
  std::vector<Figure> figures;
  std::vector<std::pair<std::string, std::string>> data;
};

SweepFigures sweep_figures(const SweepMeta& meta, const std::vector<RunRecord>& records);

/// Writes the data files and runs the figures in `dir` (run_figures).
std::vector<std::filesystem::path> plot_sweep(const SweepMeta& meta,
                                              const std::vector<RunRecord>& records,
                                              const std::filesystem::path& dir, std::ostream& warn,
                                              const std::string& gnuplot = "gnuplot");

}  // namespace idapbc::runtime
