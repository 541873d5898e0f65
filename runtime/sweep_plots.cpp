#include "sweep_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include "output_file.hpp"

namespace idapbc::runtime {

namespace {

constexpr const char* kControllerColor[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
constexpr int kBins = 30;

// Outcome colors on the maps (converged points take the palette).
const char* outcome_color(Outcome o) {
  switch (o) {
    case Outcome::Settled:
      return "#c6dbef";
    case Outcome::Unsettled:
      return "#bbbbbb";
    case Outcome::Diverged:
      return "#333333";
    case Outcome::LeftDomain:
      return "#777777";
    case Outcome::Singular:
      return "#9467bd";
    case Outcome::Invalid:
      return "#ffffff";
    case Outcome::Error:
      return "#ff7f0e";
    case Outcome::Converged:
      break;
  }
  return "#000000";
}

// A number in a gnuplot script or data file (gnuplot reads NaN as missing).
std::string gnuplot_number(double x) { return std::isfinite(x) ? fmt::format("{}", x) : "NaN"; }
double number(const nlohmann::json& j) { return std::stod(j.get<std::string>()); }

std::string axis_text(const nlohmann::json& axis) {
  const std::string unit = axis.at("unit");
  const std::string label = axis.at("label");
  return unit.empty() ? label : fmt::format("{} [{}]", label, unit);
}

std::string header(const SweepMeta& meta, const std::string& name, const std::string& title,
                   const std::string& xlabel, const std::string& ylabel, int height) {
  const std::string full =
      fmt::format("{}: {}\n{}", meta.json.at("system").at("title").get<std::string>(),
                  meta.json.at("scenario").at("title").get<std::string>(), title);
  return fmt::format(
      "# {} of a sweep (plan {}); written by idapbc (runtime/sweep_plots.cpp). Run: gnuplot {}.gp\n"
      "set terminal pngcairo size 900,{} noenhanced font \"sans,11\"\n"
      "set output {}\n"
      "set title {}\n"
      "set xlabel {}\n"
      "set ylabel {}\n"
      "set key below\n",
      gnuplot_comment(title), meta.hash, name, height, gnuplot_string(name + ".png"),
      gnuplot_string(full), gnuplot_string(xlabel), gnuplot_string(ylabel));
}

// The plane of the maps: the first two product axes with two or more values.
struct Plane {
  std::size_t x = 0, y = 0;
  double dx = 0, dy = 0;
};

bool find_plane(const SweepMeta& meta, Plane& plane) {
  std::vector<std::size_t> found;
  const nlohmann::json& axes = meta.json.at("axes");
  for (std::size_t a = 0; a < axes.size(); ++a)
    if (axes[a].contains("size") && axes[a].at("size").get<int>() >= 2) found.push_back(a);
  if (found.size() < 2) return false;
  plane.x = found[0];
  plane.y = found[1];
  const auto step = [&](std::size_t a) {
    return (number(axes[a].at("last")) - number(axes[a].at("first"))) /
           (axes[a].at("size").get<int>() - 1);
  };
  plane.dx = std::abs(step(plane.x));
  plane.dy = std::abs(step(plane.y));
  return true;
}

// Runs on the plane: every other product axis at its first value, first sample.
bool on_plane(const SweepMeta& meta, const Plane& plane, const RunRecord& r) {
  const nlohmann::json& axes = meta.json.at("axes");
  if (r.sample > 0) return false;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (a == plane.x || a == plane.y || !axes[a].contains("first")) continue;
    if (r.values[a] != number(axes[a].at("first"))) return false;
  }
  return true;
}

std::string others_note(const SweepMeta& meta, const Plane& plane) {
  const nlohmann::json& axes = meta.json.at("axes");
  std::string note;
  for (std::size_t a = 0; a < axes.size(); ++a)
    if (a != plane.x && a != plane.y)
      note +=
          fmt::format("{}{} = {}", note.empty() ? "" : ", ", axes[a].at("name").get<std::string>(),
                      axes[a].contains("first") ? axes[a].at("first").get<std::string>()
                                                : std::string("sample 0"));
  if (meta.layout.samples && note.find("sample") == std::string::npos)
    note += std::string(note.empty() ? "" : ", ") + "sample 0";
  return note.empty() ? "" : " (" + note + ")";
}

// The certified set's boundary H_d = c as contour lines, computed by gnuplot
// from certificate_map.dat into <name>_contour.dat.
std::string contour_commands(const std::string& name, double c) {
  return fmt::format(
      "set contour base\nset cntrparam levels discrete {}\nunset surface\nset view map\n"
      "set table {}\nsplot \"certificate_map.dat\" using 1:2:3 with lines notitle\n"
      "unset table\nunset contour\nset surface\n",
      gnuplot_number(c), gnuplot_string(name + "_contour.dat"));
}

// Where the level H_d = c lies on the map: kCrossed when the map has values
// on both sides (there is a contour to draw), kBelow when every value is
// below c (the whole window is inside the certified set), kAbove when none
// is. gnuplot would draw an empty contour, with a warning, for the last two.
enum class LevelSide { kCrossed, kBelow, kAbove };

LevelSide level_side(const nlohmann::json& map, double c) {
  bool below = false, above = false;
  for (const nlohmann::json& value : map.at("H_d")) {
    const double h = std::strtod(value.get<std::string>().c_str(), nullptr);
    if (h < c) below = true;
    if (h > c) above = true;
  }
  return below && above ? LevelSide::kCrossed : below ? LevelSide::kBelow : LevelSide::kAbove;
}

std::string certificate_map_data(const nlohmann::json& map) {
  const int n = map.at("points").get<int>();
  const double x0 = number(map.at("x")[0]), x1 = number(map.at("x")[1]);
  const double y0 = number(map.at("y")[0]), y1 = number(map.at("y")[1]);
  std::string text = "# x y H_d (p = M(q) q_dot0 of the base setup)\n";
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i)
      text += fmt::format("{} {} {}\n", gnuplot_number(x0 + (x1 - x0) * i / (n - 1)),
                          gnuplot_number(y0 + (y1 - y0) * j / (n - 1)),
                          map.at("H_d")[static_cast<std::size_t>(j * n + i)].get<std::string>());
    text += "\n";
  }
  return text;
}

void add_maps(const SweepMeta& meta, const std::vector<RunRecord>& records, SweepFigures& out) {
  Plane plane;
  if (!find_plane(meta, plane)) return;
  const nlohmann::json& axes = meta.json.at("axes");
  const nlohmann::json& map = meta.json.at("certificate_map");
  const bool basin = !map.is_null() && map.at("x_axis").get<std::size_t>() == plane.x &&
                     map.at("y_axis").get<std::size_t>() == plane.y;
  const nlohmann::json& cert = meta.json.at("certificate");
  if (basin) out.data.emplace_back("certificate_map.dat", certificate_map_data(map));
  const std::string xlabel = axis_text(axes[plane.x]), ylabel = axis_text(axes[plane.y]);
  const std::string note = others_note(meta, plane);
  const std::vector<std::string> controllers = meta.json.at("controllers");
  const std::string boxes =
      fmt::format("using 1:2:({}):({})", gnuplot_number(plane.dx / 2), gnuplot_number(plane.dy / 2));
  // The plot ends at the outer boxes' edges.
  const auto ends = [&](std::size_t a, double half) {
    const double first = number(axes[a].at("first")), last = number(axes[a].at("last"));
    return fmt::format("[{}:{}]", gnuplot_number(std::min(first, last) - half),
                       gnuplot_number(std::max(first, last) + half));
  };
  const std::string range = fmt::format("set xrange {}\nset yrange {}\n",
                                        ends(plane.x, plane.dx / 2), ends(plane.y, plane.dy / 2));
  // The boxes of the points whose 4th column is `code`.
  const auto only = [&](int code) {
    return fmt::format("using ($4 == {} ? $1 : 1/0):2:({}):({})", code, gnuplot_number(plane.dx / 2),
                       gnuplot_number(plane.dy / 2));
  };

  std::map<std::string, std::map<std::pair<double, double>, const RunRecord*>> by_controller;
  for (const RunRecord& r : records)
    if (on_plane(meta, plane, r))
      by_controller[r.controller][{r.values[plane.x], r.values[plane.y]}] = &r;

  for (const std::string& c : controllers) {
    const std::string name = fmt::format("{}_{}", basin ? "basin" : "map", c);
    std::string data = "# x y settling_time outcome_code\n";
    std::map<Outcome, bool> present;
    for (const auto& [xy, r] : by_controller[c]) {
      data += fmt::format("{} {} {} {}\n", gnuplot_number(xy.first), gnuplot_number(xy.second),
                          // t_outcome: the settling time, or t_end for a run that
                          // converged without entering its 2% band (one that
                          // starts next to q*)
                          gnuplot_number(r->outcome == Outcome::Converged ? r->t_outcome : NAN),
                          static_cast<int>(r->outcome));
      present[r->outcome] = true;
    }
    out.data.emplace_back(name + ".dat", data);
    std::string script = header(meta, name,
                                fmt::format("{}: outcome from each initial point, colored by the "
                                            "settling time where it converged{}",
                                            c, note),
                                xlabel, ylabel, 700);
    // A colour range of one value (no run converged, or each at t = 0)
    // is widened by gnuplot with a warning; [0:1] says the same silently.
    double latest = 0;
    for (const auto& [xy, r] : by_controller[c])
      if (r->outcome == Outcome::Converged && std::isfinite(r->t_outcome))
        latest = std::max(latest, r->t_outcome);
    script += fmt::format("set cblabel \"settling time [s]\"\nset cbrange [0:{}]\n"
                          "set palette rgb 33,13,10\n",
                          latest > 0 ? "*" : "1");
    script += "unset grid\n" + range;
    const bool certified = basin && cert.at("available").get<bool>();
    const double level = certified ? number(cert.at("c")) : NAN;
    const LevelSide side = certified ? level_side(map, level) : LevelSide::kCrossed;
    if (certified && side == LevelSide::kCrossed) script += contour_commands(name, level);
    std::vector<std::string> layers;
    const std::string file = gnuplot_string(name + ".dat");
    layers.push_back(
        fmt::format("{} {}:($4 == 0 ? $3 : 1/0) with boxxyerror fs solid 1.0 "
                    "noborder lc palette title \"converged\"",
                    file, boxes));
    for (const auto& [outcome, yes] : present) {
      if (outcome == Outcome::Converged) continue;
      layers.push_back(fmt::format("{} {} with boxxyerror fs solid 1.0 noborder lc rgb {} title {}",
                                   file, only(static_cast<int>(outcome)),
                                   gnuplot_string(outcome_color(outcome)),
                                   gnuplot_string(outcome_name(outcome))));
    }
    if (certified) {
      const std::string title = fmt::format(
          "certified: H_d < {:.4g} (standard, nominal plant){}", level,
          side == LevelSide::kBelow   ? ", all of this window"
          : side == LevelSide::kAbove ? ", none of this window"
                                      : "");
      // Without a contour the legend still says what the estimate is.
      layers.push_back(fmt::format("{} with lines lw 2.5 lc rgb \"#000000\" title {}",
                                   side == LevelSide::kCrossed
                                       ? gnuplot_string(name + "_contour.dat")
                                       : std::string("keyentry"),
                                   gnuplot_string(title)));
    }
    std::string plot = "plot ";
    for (std::size_t i = 0; i < layers.size(); ++i) plot += (i ? ", \\\n     " : "") + layers[i];
    script += plot + "\n";
    out.figures.push_back({name, script});
  }

  // Each adaptive law against the standard controller, point by point.
  if (std::find(controllers.begin(), controllers.end(), "standard") == controllers.end()) return;
  for (const std::string& c : controllers) {
    if (c == "standard") continue;
    const std::string name = "adaptive_minus_standard_" + c;
    std::string data =
        "# x y settling_difference at_rest (0 both, 1 adaptive only, 2 standard only, 3 neither)\n";
    double largest = 0;
    for (const auto& [xy, r] : by_controller[c]) {
      const auto s = by_controller["standard"].find(xy);
      if (s == by_controller["standard"].end()) continue;
      // At rest: converged to q*, or settled elsewhere.
      const auto rest = [](const RunRecord* x) {
        return x->outcome == Outcome::Converged || x->outcome == Outcome::Settled;
      };
      const bool a = rest(r), b = rest(s->second);
      const double d = a && b ? r->settling_time - s->second->settling_time : NAN;
      if (std::isfinite(d)) largest = std::max(largest, std::abs(d));
      data += fmt::format("{} {} {} {}\n", gnuplot_number(xy.first), gnuplot_number(xy.second), gnuplot_number(d),
                          a && b ? 0
                          : a    ? 1
                          : b    ? 2
                                 : 3);
    }
    out.data.emplace_back(name + ".dat", data);
    std::string script = header(
        meta, name,
        fmt::format("settling time where both come to rest, adaptive ({} law) minus standard "
                    "(blue: adaptive sooner){}",
                    c, note),
        xlabel, ylabel, 700);
    script += fmt::format(
        "set cblabel \"difference [s]\"\nset palette defined (-1 \"#2166ac\", 0 \"#f7f7f7\", 1 "
        "\"#b2182b\")\nset cbrange [{}:{}]\nunset grid\n{}",
        gnuplot_number(-std::max(largest, 1e-9)), gnuplot_number(std::max(largest, 1e-9)), range);
    const std::string file = gnuplot_string(name + ".dat");
    script += fmt::format(
        "plot {0} {1}:($4 == 0 ? $3 : 1/0) with boxxyerror fs solid 1.0 noborder lc palette "
        "title \"both at rest\", \\\n"
        "     {0} {2} with boxxyerror fs solid 1.0 noborder lc rgb "
        "\"#2ca02c\" title \"only adaptive at rest\", \\\n"
        "     {0} {3} with boxxyerror fs solid 1.0 noborder lc rgb "
        "\"#ff7f0e\" title \"only standard at rest\", \\\n"
        "     {0} {4} with boxxyerror fs solid 1.0 noborder lc rgb "
        "\"#777777\" title \"neither at rest\"\n",
        file, boxes, only(1), only(2), only(3));
    out.figures.push_back({name, script});
  }
}

// A histogram per controller of one value, in kBins bins over the range of
// all of them, as one data file of bin centers and counts.
void add_histogram(const SweepMeta& meta, const std::vector<RunRecord>& records,
                   const std::string& name, const std::string& quantity, const std::string& xlabel,
                   double (*value)(const RunRecord&, std::size_t), std::size_t which,
                   bool (*include)(const RunRecord&), SweepFigures& out) {
  const std::vector<std::string> controllers = meta.json.at("controllers");
  std::map<std::string, std::vector<double>> values;
  double lo = INFINITY, hi = -INFINITY;
  for (const RunRecord& r : records) {
    if (!include(r)) continue;
    const double x = value(r, which);
    if (!std::isfinite(x)) continue;
    values[r.controller].push_back(x);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (values.empty()) return;
  if (!(hi > lo)) hi = lo + 1;
  const double width = (hi - lo) / kBins;
  std::string data = "# bin_center";
  for (const std::string& c : controllers) data += " " + c;
  data += "\n";
  std::map<std::string, std::vector<int>> counts;
  for (const std::string& c : controllers) {
    counts[c].assign(kBins, 0);
    for (double x : values[c])
      ++counts[c]
              [static_cast<std::size_t>(std::min(kBins - 1, static_cast<int>((x - lo) / width)))];
  }
  for (int b = 0; b < kBins; ++b) {
    data += gnuplot_number(lo + (b + 0.5) * width);
    for (const std::string& c : controllers) data += fmt::format(" {}", counts[c][b]);
    data += "\n";
  }
  out.data.emplace_back(name + ".dat", data);
  std::string script = header(meta, name, quantity, xlabel, "runs", 540);
  script += fmt::format(
      "set grid\nset style fill transparent solid 0.45 noborder\n"
      "set boxwidth {} absolute\n",
      gnuplot_number(width));
  std::string plot = "plot ";
  for (std::size_t c = 0; c < controllers.size(); ++c)
    plot += fmt::format(
        "{}{} using 1:{} with boxes lc rgb \"{}\" title {}", c ? ", \\\n     " : "",
        gnuplot_string(name + ".dat"), c + 2, kControllerColor[c % 4],
        gnuplot_string(fmt::format("{} ({} runs)", controllers[c], values[controllers[c]].size())));
  script += plot + "\n";
  out.figures.push_back({name, script});
}

}  // namespace

SweepFigures sweep_figures(const SweepMeta& meta, const std::vector<RunRecord>& records) {
  SweepFigures out;
  add_maps(meta, records, out);
  add_histogram(
      meta, records, "settling_time_histogram", "settling time of the converged runs",
      "settling time [s]", [](const RunRecord& r, std::size_t) { return r.settling_time; }, 0,
      [](const RunRecord& r) { return r.outcome == Outcome::Converged; }, out);
  const nlohmann::json& inputs = meta.json.at("inputs");
  for (std::size_t j = 0; j < inputs.size(); ++j) {
    const std::string u = inputs[j].at("name");
    const std::string unit = inputs[j].at("unit");
    add_histogram(
        meta, records, fmt::format("peak_abs_{}_histogram", u),
        fmt::format("peak |{}| of the runs that reached t_end", u),
        unit.empty() ? fmt::format("max |{}|", u) : fmt::format("max |{}| [{}]", u, unit),
        [](const RunRecord& r, std::size_t k) { return r.peak_abs_u[k]; }, j,
        [](const RunRecord& r) {
          return r.outcome == Outcome::Converged || r.outcome == Outcome::Settled ||
                 r.outcome == Outcome::Unsettled;
        },
        out);
  }
  return out;
}

std::vector<std::filesystem::path> plot_sweep(const SweepMeta& meta,
                                              const std::vector<RunRecord>& records,
                                              const std::filesystem::path& dir, std::ostream& warn,
                                              const std::string& gnuplot) {
  const SweepFigures figures = sweep_figures(meta, records);
  for (const auto& [name, text] : figures.data) write_output_file(dir / name, text);
  return run_figures(figures.figures, dir, warn, gnuplot);
}

}  // namespace idapbc::runtime
