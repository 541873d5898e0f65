// Figures of a scenario with gnuplot: one script and one PNG per quantity,
// adaptive and standard overlaid, scripts kept beside the figures.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "simulate.hpp"
#include "system_abi.h"

namespace idapbc::runtime {

/// One figure: `name` (the .gp script and .png share it) and the script text.
struct Figure {
  std::string name;
  std::string script;
};

/// The figures of one scenario, reading the CSV files written beside them:
/// each coordinate against time ("coordinate_<q>", "rad" shown in degrees),
/// each input ("input_<u>"), the estimates against the true values
/// ("estimates", when an adaptive run has rows), each phase portrait
/// ("phase_<q>", q against q_dot) and H_d on a log scale with H_d* of the
/// adaptive loop ("energy"; both less H_d(q*, 0) when that is not 0). Runs
/// with fewer than 2 rows are left out; with none left there are no figures.
/// With the firmware loop, the coordinates and inputs of the exact-loop runs
/// are drawn beside them, thin and dashed. pngcairo, 900 x 540.
std::vector<Figure> scenario_figures(const idapbc_system& system, const ScenarioRuns& runs);

/// Writes the figures' scripts into `dir` and runs `gnuplot script.gp` there
/// for each. A missing gnuplot, a script that fails (its output is quoted),
/// gnuplot's own warnings (but its notes that it widened an axis of one value)
/// or a scenario with nothing to plot is a warning on `warn`, not an error;
/// the warnings name the scripts in `shown_dir` (default `dir`: a staging
/// folder passes the folder it becomes). Returns the PNG files produced.
std::vector<std::filesystem::path> plot_scenario(const idapbc_system& system,
                                                 const ScenarioRuns& runs,
                                                 const std::filesystem::path& dir,
                                                 std::ostream& warn,
                                                 const std::string& gnuplot = "gnuplot",
                                                 const std::filesystem::path& shown_dir = {});

/// Writes each figure's script into `dir` and runs `gnuplot script.gp` there
/// (plot_scenario's second half): a missing gnuplot or a failing script is a
/// warning on `warn`. Returns the PNG files produced.
std::vector<std::filesystem::path> run_figures(const std::vector<Figure>& figures,
                                               const std::filesystem::path& dir,
                                               std::ostream& warn,
                                               const std::string& gnuplot = "gnuplot",
                                               const std::filesystem::path& shown_dir = {});

/// `text` as a gnuplot double-quoted string in which nothing is substituted:
/// letters, digits, space and . , : + - * / = ( ) [ ] < > _ # and UTF-8 bytes
/// stay, every other byte (backquote, $, @, quotes, backslash, %, ;, control
/// characters) is an octal escape \ooo. gnuplot prints it back as `text`.
std::string gnuplot_string(const std::string& text);

/// `text` made safe for a `#` comment line: control characters and
/// backslashes become spaces, so the comment cannot end early.
std::string gnuplot_comment(const std::string& text);

}  // namespace idapbc::runtime
