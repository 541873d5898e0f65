#include "plots.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string_view>

#include "csv_output.hpp"
#include "process.hpp"

namespace idapbc::runtime {

namespace {

constexpr const char* kRunColor[] = {"#1f77b4", "#d62728"};  // adaptive, standard
constexpr const char* kSeriesColor[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                        "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

const char* run_color(Controller c) { return kRunColor[c == Controller::Adaptive ? 0 : 1]; }
const char* series_color(int i) { return kSeriesColor[i % 8]; }

bool is_angle(const idapbc_named& q) { return std::string(q.unit) == "rad"; }

// Unit as plotted: angles in degrees.
std::string plotted_unit(const idapbc_named& q, const char* per = "") {
  const std::string unit = is_angle(q) ? "deg" : q.unit;
  if (unit.empty()) return *per ? fmt::format("1{}", per) : "";
  return unit + per;
}

std::string axis_label(const std::string& what, const std::string& unit) {
  return unit.empty() ? what : fmt::format("{} [{}]", what, unit);
}

// A gnuplot `using` column (1-based), in degrees for angles.
std::string column(int index, bool degrees) {
  return degrees ? fmt::format("(${}*180/pi)", index + 1) : std::to_string(index + 1);
}

std::string run_title(const ScenarioRuns& runs, const RunResult& run) {
  std::string title = run.controller == Controller::Adaptive
                          ? fmt::format("adaptive ({} law)", law_name(runs.setup.law))
                          : std::string("standard");
  if (run.firmware) title += ", firmware loop";
  if (run.reference) title += ", exact loop";
  if (run.integration.failed)
    title += fmt::format(" - failed at t = {:.4g} s", run.metrics.t_final);
  return title;
}

class ScriptWriter {
 public:
  ScriptWriter(const idapbc_system& system, const ScenarioRuns& runs) : system_(system), runs_(runs) {}

  Figure begin(const std::string& name, const std::string& quantity, const std::string& xlabel,
               const std::string& ylabel) const {
    std::string title = fmt::format("{}: {}\n{}", system_.title, runs_.setup.title, quantity);
    if (!runs_.overrides.empty()) {
      std::string set;
      for (const std::string& o : runs_.overrides) set += " " + o;
      title += "   (--set" + set + ")";
    }
    Figure f{name, ""};
    f.script = fmt::format(
        "# {} of {} / {}; written by idapbc (runtime/plots.cpp). Run: gnuplot {}.gp\n"
        "set terminal pngcairo size 900,540 noenhanced font \"sans,11\"\n"
        "set output {}\n"
        "set datafile separator \",\"\n"
        "set title {}\n"
        "set xlabel {}\n"
        "set ylabel {}\n"
        "set grid\n"
        "set key below\n",
        gnuplot_comment(quantity), system_.name, runs_.setup.scenario, name,
        gnuplot_string(name + ".png"),
        gnuplot_string(title), gnuplot_string(xlabel), gnuplot_string(ylabel));
    return f;
  }

  // One curve of a run's CSV.
  std::string curve(const RunResult& run, const std::string& using_, const std::string& style,
                    const std::string& color, const std::string& title) const {
    return fmt::format("{} skip 1 using {} with lines {} lc rgb \"{}\" title {}",
                       gnuplot_string(run_csv_name(run)),
                       using_, style, color, gnuplot_string(title));
  }

 private:
  const idapbc_system& system_;
  const ScenarioRuns& runs_;
};

std::string plot_command(const std::vector<std::string>& curves) {
  std::string text = "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) text += (i ? ", \\\n     " : "") + curves[i];
  return text + "\n";
}

// H_d at the equilibrium (q*, p = 0), its minimum: the energy figure draws
// H_d less this, so that a V_d whose minimum is not 0 (a hanging chain's
// -m g l) still has a log scale.
double energy_at_equilibrium(const idapbc_system& system, const std::vector<double>& prm) {
  const std::size_t n = static_cast<std::size_t>(system.n);
  std::vector<double> p(n, 0.0), y_d(static_cast<std::size_t>(system.m)), grad(n), w(n);
  double H_d = 0;
  system.energy(system.q_star, p.data(), prm.data(), &H_d, y_d.data(), grad.data(), w.data());
  return H_d;
}

std::string constant_line(double value, const std::string& color, const std::string& title) {
  return fmt::format("{} with lines dt 2 lw 1.5 lc rgb \"{}\" title {}", value, color,
                     gnuplot_string(title));
}

// gnuplot's output less its notes that an axis had a single value and was
// widened ("Warning: empty y range [0:0], adjusting to [-1:1]"): a signal
// that stays constant (an input that is never used, a coordinate at rest)
// draws correctly, and the note would read as a fault.
std::string without_range_adjustments(const std::string& output) {
  static const std::regex adjusted(
      R"(^Warning: empty \w+ range \[[^\]]*\], adjusting to \[[^\]]*\]$)");
  std::string kept;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);)
    if (!std::regex_match(line, adjusted)) kept += line + "\n";
  return kept.find_first_not_of(" \n") == std::string::npos ? std::string() : kept;
}

}  // namespace

std::string gnuplot_string(const std::string& text) {
  // gnuplot substitutes `command` output and @macros into a line before it
  // parses its strings, and double-quoted strings are no exception. Every
  // byte that is not plainly inert is written as an octal escape, which the
  // string parser decodes only after substitution: the text shows as typed
  // and nothing in it is run or expanded.
  static constexpr std::string_view inert =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 .,:+-*/=()[]<>_#";
  std::string quoted = "\"";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (inert.find(c) != std::string_view::npos || byte >= 0x80)  // UTF-8 passes as bytes
      quoted += c;
    else
      quoted += fmt::format("\\{:03o}", byte);
  }
  return quoted + "\"";
}

std::string gnuplot_comment(const std::string& text) {
  // A comment ends at a newline (or a \ continuation of it); neither may
  // reach the script from a title.
  std::string safe;
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    safe += byte < 0x20 || byte == 0x7f || c == '\\' ? ' ' : c;
  }
  return safe;
}

std::vector<Figure> scenario_figures(const idapbc_system& system, const ScenarioRuns& runs) {
  std::vector<const RunResult*> plotted;
  for (const RunResult& run : runs.runs)
    if (run.integration.rows >= 2) plotted.push_back(&run);
  if (plotted.empty()) return {};
  // The exact-loop runs beside firmware runs: thin dashed curves of the same colour.
  std::vector<const RunResult*> references;
  for (const RunResult& run : runs.exact_runs)
    if (run.integration.rows >= 2) references.push_back(&run);
  const RowLayout layout(system);
  const ScriptWriter writer(system, runs);
  const std::string time_axis = "time [s]";
  std::vector<Figure> figures;

  for (int i = 0; i < system.n; ++i) {
    const idapbc_named& q = system.coordinates[i];
    const bool degrees = is_angle(q);
    const std::string what = fmt::format("{} {}", q.label, q.name);
    Figure f = writer.begin(fmt::format("coordinate_{}", q.name), what, time_axis,
                            axis_label(what, plotted_unit(q)));
    std::vector<std::string> curves;
    for (const RunResult* run : plotted)
      curves.push_back(writer.curve(*run, "1:" + column(layout.q(i), degrees), "lw 2",
                                    run_color(run->controller), run_title(runs, *run)));
    for (const RunResult* run : references)
      curves.push_back(writer.curve(*run, "1:" + column(layout.q(i), degrees), "lw 1 dt 2",
                                    run_color(run->controller), run_title(runs, *run)));
    const double target = degrees ? system.q_star[i] * 180 / 3.14159265358979323846 : system.q_star[i];
    curves.push_back(constant_line(target, "gray40", fmt::format("target {}* = {:.4g}", q.name, target)));
    f.script += plot_command(curves);
    figures.push_back(f);
  }

  for (int j = 0; j < system.m; ++j) {
    const idapbc_named& u = system.inputs[j];
    const std::string what = fmt::format("{} {}", u.label, u.name);
    Figure f = writer.begin(fmt::format("input_{}", u.name), what, time_axis,
                            axis_label(what, u.unit));
    std::vector<std::string> curves;
    for (const RunResult* run : plotted)
      curves.push_back(writer.curve(*run, "1:" + column(layout.u(j), false), "lw 1.5",
                                    run_color(run->controller), run_title(runs, *run)));
    for (const RunResult* run : references)
      curves.push_back(writer.curve(*run, "1:" + column(layout.u(j), false), "lw 1 dt 2",
                                    run_color(run->controller), run_title(runs, *run)));
    if (const auto& u_max = runs.setup.hardware.u_max) {
      curves.push_back(constant_line((*u_max)[j], "gray40", fmt::format("saturation +-{:g}", (*u_max)[j])));
      curves.push_back(constant_line(-(*u_max)[j], "gray40", ""));
    }
    f.script += plot_command(curves);
    figures.push_back(f);
  }

  for (const RunResult* run : plotted) {
    if (run->controller != Controller::Adaptive || system.k == 0) continue;
    Figure f = writer.begin("estimates", "parameter estimates of the adaptive controller",
                            time_axis, "estimate");
    std::vector<std::string> curves;
    for (int i = 0; i < system.k; ++i) {
      const idapbc_named& b = system.uncertain[i];
      curves.push_back(writer.curve(*run, "1:" + column(layout.beta_hat(i), false), "lw 2",
                                    series_color(i), fmt::format("{}_hat ({})", b.name, b.label)));
      curves.push_back(constant_line(runs.setup.beta_true[i], series_color(i),
                                     fmt::format("true {} = {:.4g}", b.name, runs.setup.beta_true[i])));
    }
    f.script += plot_command(curves);
    figures.push_back(f);
  }

  for (int i = 0; i < system.n; ++i) {
    const idapbc_named& q = system.coordinates[i];
    const bool degrees = is_angle(q);
    const std::string what = fmt::format("{} {}", q.label, q.name);
    Figure f = writer.begin(fmt::format("phase_{}", q.name),
                            fmt::format("phase portrait of {}", q.name),
                            axis_label(what, plotted_unit(q)),
                            axis_label(fmt::format("{}_dot", q.name), plotted_unit(q, "/s")));
    std::vector<std::string> curves;
    for (const RunResult* run : plotted)
      curves.push_back(writer.curve(
          *run, column(layout.q(i), degrees) + ":" + column(layout.q_dot(i), degrees), "lw 1.5",
          run_color(run->controller), run_title(runs, *run)));
    f.script += plot_command(curves);
    figures.push_back(f);
  }

  // The firmware's acceleration estimate against the plant's acceleration.
  const RowLayout firmware_layout(system, true);
  for (int i = 0; i < system.n; ++i) {
    const idapbc_named& q = system.coordinates[i];
    const bool degrees = is_angle(q);
    std::vector<std::string> curves;
    for (const RunResult* run : plotted) {
      // Only the adaptive controller uses q_ddot.
      if (!run->firmware || run->controller != Controller::Adaptive) continue;
      curves.push_back(writer.curve(*run, "1:" + column(firmware_layout.q_ddot_est(i), degrees),
                                    "lw 1", "gray50", fmt::format("firmware's estimate of {}_ddot", q.name)));
      curves.push_back(writer.curve(*run, "1:" + column(firmware_layout.q_ddot(i), degrees),
                                    "lw 1.5", run_color(run->controller),
                                    fmt::format("{}_ddot of the plant, {}", q.name, run_title(runs, *run))));
    }
    if (curves.empty()) break;
    Figure f = writer.begin(fmt::format("acceleration_{}", q.name),
                            fmt::format("acceleration of {}: the plant's and the firmware's estimate", q.name),
                            time_axis, axis_label(fmt::format("{}_ddot", q.name), plotted_unit(q, "/s^2")));
    f.script += plot_command(curves);
    figures.push_back(f);
  }

  // Above the minimum H_d(q*, 0) when that is not 0; a log scale of H_d
  // itself would have no point to draw when the minimum is negative.
  const double minimum = energy_at_equilibrium(system, runs.setup.prm);
  const bool shifted = minimum != 0 && std::isfinite(minimum);
  const std::string H_d = shifted ? "H_d - H_d(q*)" : "H_d";
  const std::string H_d_star = shifted ? "H_d* - H_d(q*)" : "H_d*";
  const auto energy_column = [&](int index) {
    return shifted ? fmt::format("(${} - ({}))", index + 1, minimum) : column(index, false);
  };
  Figure energy = writer.begin(
      "energy",
      shifted ? fmt::format("closed-loop energy above its minimum H_d(q*) = {:.6g} (log scale)",
                            minimum)
              : std::string("closed-loop energy H_d (log scale)"),
      time_axis, H_d + ", " + H_d_star);
  energy.script += "set logscale y\nset format y \"%.0e\"\n";
  std::vector<std::string> curves;
  for (const RunResult* run : plotted) {
    curves.push_back(writer.curve(*run, "1:" + energy_column(layout.H_d()), "lw 2",
                                  run_color(run->controller), H_d + ", " + run_title(runs, *run)));
    if (run->controller == Controller::Adaptive)
      curves.push_back(writer.curve(*run, "1:" + energy_column(layout.H_d_star()), "lw 2 dt 2",
                                    run_color(run->controller),
                                    H_d_star + " = " + H_d + " + parameter error, adaptive"));
  }
  energy.script += plot_command(curves);
  figures.push_back(energy);
  return figures;
}

std::vector<std::filesystem::path> plot_scenario(const idapbc_system& system,
                                                 const ScenarioRuns& runs,
                                                 const std::filesystem::path& dir,
                                                 std::ostream& warn, const std::string& gnuplot,
                                                 const std::filesystem::path& shown_dir) {
  const std::vector<Figure> figures = scenario_figures(system, runs);
  if (figures.empty()) {
    warn << fmt::format("warning: {} {}: no run has 2 rows to plot; no figures\n", system.name,
                        runs.setup.scenario);
    return {};
  }
  return run_figures(figures, dir, warn, gnuplot, shown_dir);
}

std::vector<std::filesystem::path> run_figures(const std::vector<Figure>& figures,
                                               const std::filesystem::path& dir,
                                               std::ostream& warn, const std::string& gnuplot,
                                               const std::filesystem::path& shown_dir) {
  const std::filesystem::path& shown = shown_dir.empty() ? dir : shown_dir;
  if (!find_program(gnuplot)) {
    warn << fmt::format("warning: {} not found on PATH; figures skipped (--no-plot silences this)\n",
                        gnuplot);
    return {};
  }
  std::vector<std::filesystem::path> pngs;
  for (const Figure& figure : figures) {
    const std::filesystem::path script = dir / (figure.name + ".gp");
    const std::filesystem::path log = dir / (figure.name + ".log");
    if (!(std::ofstream(script) << figure.script)) {
      warn << fmt::format("warning: cannot write {}; figure skipped\n", script.string());
      continue;
    }
    // No shell: gnuplot gets the script's name as its one argument.
    const ProcessResult run = run_program({gnuplot, script.filename().string()}, dir, log);
    std::stringstream output;
    output << std::ifstream(log).rdbuf();
    std::error_code ignored;
    std::filesystem::remove(log, ignored);
    const std::string shown_script = (shown / script.filename()).string();
    if (!run.ok()) {
      warn << fmt::format("warning: gnuplot failed on {} ({}):\n{}", shown_script,
                          run.failure.empty() ? fmt::format("exit status {}", run.status)
                                              : run.failure,
                          output.str());
      continue;
    }
    const std::string remarks = without_range_adjustments(output.str());
    if (!remarks.empty())  // gnuplot's own warnings, e.g. about empty data
      warn << fmt::format("warning: gnuplot on {}:\n{}", shown_script, remarks);
    pngs.push_back(dir / (figure.name + ".png"));
  }
  return pngs;
}

}  // namespace idapbc::runtime
