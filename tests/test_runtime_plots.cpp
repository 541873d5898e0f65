// The gnuplot scripts of runtime/plots.hpp for ball and beam: one figure per
// quantity, angles in degrees, axes labelled from the table's names and
// units, adaptive and standard overlaid; and gnuplot's string quoting.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fixtures/hand_ball_and_beam.hpp"
#include "csv_output.hpp"
#include "plots.hpp"
#include "process.hpp"
#include "simulate_command.hpp"
#include "trajectory.hpp"

namespace {

using namespace idapbc::runtime;

const idapbc_system& sys() { return *hand_ball_and_beam(); }

const Figure& figure(const std::vector<Figure>& figures, const std::string& name) {
  const auto it = std::find_if(figures.begin(), figures.end(),
                               [&](const Figure& f) { return f.name == name; });
  REQUIRE(it != figures.end());
  return *it;
}

ScenarioRuns short_case1() {
  SimulateOptions o;
  o.set = {"t_end=1"};
  return simulate_scenario(sys(), 0, o);
}

}  // namespace

TEST_CASE("ball and beam figures: names, degrees, labels with units, both controllers") {
  const ScenarioRuns runs = short_case1();
  const std::vector<Figure> figures = scenario_figures(sys(), runs);
  std::vector<std::string> names;
  for (const Figure& f : figures) names.push_back(f.name);
  CHECK(names == std::vector<std::string>{"coordinate_q1", "coordinate_q2", "input_u", "estimates",
                                          "phase_q1", "phase_q2", "energy"});

  const std::string& q1 = figure(figures, "coordinate_q1").script;
  CHECK_THAT(q1, Catch::Contains("set ylabel \"ball position q1 [m]\"") &&
                     Catch::Contains("set xlabel \"time [s]\"") &&
                     Catch::Contains("\"adaptive.csv\" skip 1 using 1:2 ") &&
                     Catch::Contains("\"standard.csv\" skip 1 using 1:2 ") &&
                     Catch::Contains("title \"adaptive (paper law)\"") &&
                     Catch::Contains("set output \"coordinate_q1.png\""));
  const std::string& q2 = figure(figures, "coordinate_q2").script;
  CHECK_THAT(q2, Catch::Contains("set ylabel \"beam angle q2 [deg]\"") &&
                     Catch::Contains("using 1:($3*180/pi)"));
  CHECK_THAT(figure(figures, "input_u").script, Catch::Contains("beam torque u [N m]"));
  CHECK_THAT(figure(figures, "phase_q2").script,
             Catch::Contains("q2_dot [deg/s]") && Catch::Contains("using ($3*180/pi):($5*180/pi)"));
  const std::string& estimates = figure(figures, "estimates").script;
  CHECK_THAT(estimates, Catch::Contains("beta4_hat (beam inertia error)") &&
                            Catch::Contains("true beta4 = 0.05"));
  CHECK(estimates.find("standard.csv") == std::string::npos);  // the standard loop has none
  CHECK_THAT(figure(figures, "energy").script, Catch::Contains("set logscale y"));
}

TEST_CASE("a failed run is plotted up to where it stopped and says so; no rows, no curve") {
  SimulateOptions o;
  o.set = {"t_end=1", "beta_true=0,0,0,0"};  // adaptive: singular loop at t = 0
  const ScenarioRuns runs = simulate_scenario(sys(), 0, o);
  const std::vector<Figure> figures = scenario_figures(sys(), runs);
  const std::string& q1 = figure(figures, "coordinate_q1").script;
  CHECK(q1.find("adaptive") == std::string::npos);
  CHECK_THAT(q1, Catch::Contains("standard.csv"));
  CHECK(std::none_of(figures.begin(), figures.end(),
                     [](const Figure& f) { return f.name == "estimates"; }));
}

namespace {

// Text that gnuplot would run or expand if it reached a script as typed.
const std::vector<std::string> kHostile = {
    "Ball `touch owned-backquote` beam",
    "$(touch owned-dollar) and ${HOME}",
    "a; system(\"touch owned-system\"); b",
    "eval 'system(\"touch owned-eval\")'",
    "quotes \" ' and \\ backslash",
    "100% sure %s %d",
    "@macro and @@ at",
    "line\nsystem(\"touch owned-newline\")",
    "tab\tand \x7f delete",
    "h\xc3\xa9llo \xe2\x80\x94 utf-8",
};

std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(IDAPBC_BINARY_DIR) / "tests" /
                                    "scratch" / ("plots_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

bool owned(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().filename().string().rfind("owned", 0) == 0) return true;
  return false;
}

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("gnuplot strings: the text comes back as typed, and nothing in it runs") {
  REQUIRE(find_program("gnuplot"));
  const std::filesystem::path dir = scratch_dir("strings");
  std::string script = "set print \"printed.txt\"\n";
  std::string expected;
  for (const std::string& text : kHostile) {
    script += "print " + gnuplot_string(text) + "\n";
    expected += text + "\n";
    CHECK(gnuplot_string(text).find('`') == std::string::npos);
  }
  std::ofstream(dir / "strings.gp") << script;
  const ProcessResult run = run_program({"gnuplot", "strings.gp"}, dir, dir / "gnuplot.log");
  INFO(read(dir / "gnuplot.log"));
  REQUIRE(run.ok());
  CHECK(read(dir / "printed.txt") == expected);
  CHECK_FALSE(owned(dir));
  CHECK(gnuplot_string("plain text (m) = 1.5") == "\"plain text (m) = 1.5\"");
}

TEST_CASE("gnuplot comments cannot end early") {
  REQUIRE(find_program("gnuplot"));
  const std::filesystem::path dir = scratch_dir("comments");
  std::string script;
  for (const std::string& text : kHostile) script += "# " + gnuplot_comment(text) + "\n";
  script += "# trailing \\\n" + std::string("# ") + gnuplot_comment("x \\") + "\n";
  CHECK(gnuplot_comment("a\nb\\").find_first_of("\n\\") == std::string::npos);
  std::ofstream(dir / "comments.gp") << script;
  REQUIRE(run_program({"gnuplot", "comments.gp"}, dir, dir / "gnuplot.log").ok());
  CHECK_FALSE(owned(dir));
}

TEST_CASE("every scenario figure is drawn from hostile names, labels and titles without running them") {
  REQUIRE(find_program("gnuplot"));
  // The table's free text, as a spec would give it (hand-written fixture,
  // copied so that its strings can be replaced).
  idapbc_system hostile = sys();
  std::vector<idapbc_named> coordinates(sys().coordinates, sys().coordinates + sys().n);
  std::vector<idapbc_named> inputs(sys().inputs, sys().inputs + sys().m);
  std::vector<idapbc_named> uncertain(sys().uncertain, sys().uncertain + sys().k);
  for (auto* list : {&coordinates, &inputs, &uncertain})
    for (std::size_t i = 0; i < list->size(); ++i) {
      (*list)[i].label = kHostile[i % kHostile.size()].c_str();
      (*list)[i].unit = kHostile[(i + 3) % kHostile.size()].c_str();
    }
  hostile.coordinates = coordinates.data();
  hostile.inputs = inputs.data();
  hostile.uncertain = uncertain.data();
  hostile.title = kHostile[0].c_str();
  ScenarioRuns runs = short_case1();
  runs.setup.title = kHostile[7];
  const std::filesystem::path dir = scratch_dir("figures");
  for (const RunResult& run : runs.runs) write_run_csv(dir, hostile, run);
  std::ostringstream warnings;
  const auto pngs = plot_scenario(hostile, runs, dir, warnings);
  INFO(warnings.str());
  CHECK(pngs.size() == scenario_figures(hostile, runs).size());
  CHECK_FALSE(owned(dir));
}

namespace {

// The ball and beam with V_d less 5: its minimum H_d(q*, 0) is -5, as a
// hanging chain's V_d = -m g l cos(theta) has a negative minimum.
constexpr double kEnergyShift = -5;

void shifted_energy(const double* q, const double* p, const double* prm, double* H_d,
                    double* y_d, double* grad_q_Hd, double* Md_inv_p) {
  sys().energy(q, p, prm, H_d, y_d, grad_q_Hd, Md_inv_p);
  *H_d += kEnergyShift;
}

}  // namespace

TEST_CASE("a negative minimum of H_d: the energy figure draws H_d - H_d(q*) and gnuplot draws it") {
  REQUIRE(find_program("gnuplot"));
  idapbc_system shifted = sys();
  shifted.energy = shifted_energy;
  SimulateOptions o;
  o.set = {"t_end=1"};
  const ScenarioRuns runs = simulate_scenario(shifted, 0, o);
  const std::string energy = figure(scenario_figures(shifted, runs), "energy").script;
  const RowLayout layout(shifted);
  const auto shifted_column = [](int index) {
    return fmt::format("using 1:(${} - (-5))", index + 1);
  };
  CHECK_THAT(energy, Catch::Contains(shifted_column(layout.H_d())) &&
                         Catch::Contains(shifted_column(layout.H_d_star())) &&
                         Catch::Contains("above its minimum H_d(q*) = -5 (log scale)") &&
                         Catch::Contains("title \"H_d - H_d(q*), standard\""));
  // The unshifted table keeps the plain column.
  CHECK_THAT(figure(scenario_figures(sys(), short_case1()), "energy").script,
             Catch::Contains(fmt::format("using 1:{} ", layout.H_d() + 1)));

  const std::filesystem::path dir = scratch_dir("shifted_energy");
  for (const RunResult& run : runs.runs) write_run_csv(dir, shifted, run);
  std::ostringstream warnings;
  const auto pngs = plot_scenario(shifted, runs, dir, warnings);
  INFO(warnings.str());
  CHECK(warnings.str().empty());
  CHECK(std::filesystem::exists(dir / "energy.png"));
}

TEST_CASE("gnuplot's note that it widened an axis of one value is not a warning; others are") {
  REQUIRE(find_program("gnuplot"));
  const std::filesystem::path dir = scratch_dir("one_value");
  std::ofstream(dir / "flat.csv") << "t,y\n0,0\n1,0\n2,0\n";
  const std::string head =
      "set terminal pngcairo\nset datafile separator \",\"\nset output \"{}.png\"\n";
  // An input that is never used: a flat line at 0.
  const Figure flat{"flat",
                    fmt::format(head, "flat") + "plot \"flat.csv\" skip 1 using 1:2 with lines\n"};
  std::ostringstream quiet;
  CHECK(run_figures({flat}, dir, quiet, "gnuplot", "results") ==
        std::vector<std::filesystem::path>{dir / "flat.png"});
  CHECK(quiet.str().empty());
  // A missing file is reported, named in the folder shown, and the note
  // about the widened axis beside it is left out.
  const Figure missing{"missing", fmt::format(head, "missing") +
                                      "plot \"flat.csv\" skip 1 using 1:2 with lines, "
                                      "\"nothere.csv\" using 1:2 with lines\n"};
  std::ostringstream loud;
  run_figures({missing}, dir, loud, "gnuplot", "results");
  CHECK_THAT(loud.str(), Catch::StartsWith("warning: gnuplot on results/missing.gp:\n") &&
                             Catch::Contains("Cannot find or open file \"nothere.csv\""));
  CHECK(loud.str().find("adjusting") == std::string::npos);
}
