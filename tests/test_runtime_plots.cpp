// The gnuplot scripts of runtime/plots.hpp for ball and beam: one figure per
// quantity, angles in degrees, axes labelled from the table's names and
// units, adaptive and standard overlaid; and gnuplot's string quoting.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "fixtures/hand_ball_and_beam.hpp"
#include "plots.hpp"
#include "simulate_command.hpp"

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

TEST_CASE("gnuplot strings escape quotes, backslashes and newlines") {
  CHECK(gnuplot_string("a \"b\" \\c\nd") == "\"a \\\"b\\\" \\\\c\\nd\"");
}
