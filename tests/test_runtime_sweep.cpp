// The sweep engine of runtime/sweep_*.hpp on the hand-written ball and beam:
// plans are checked before anything runs, runs are enumerated with stable
// indices and reproducible draws, outcomes are classified from the runs'
// failures, rows read back exactly and do not depend on the order they were
// computed in, and the certified basin estimate holds: no standard run on
// the nominal plant that starts inside it leaves the domain, and those near
// q* converge.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "fixtures/hand_ball_and_beam.hpp"
#include "sweep_engine.hpp"
#include "sweep_record.hpp"
#include "sweep_runs.hpp"
#include "user_error.hpp"

namespace {

using namespace idapbc::runtime;

const idapbc_system& sys() { return *hand_ball_and_beam(); }

Axis grid(const std::string& name, double a, double b, int points) {
  Axis axis;
  axis.name = name;
  axis.kind = AxisKind::Grid;
  axis.a = a;
  axis.b = b;
  axis.points = points;
  return axis;
}

Axis sampled(const std::string& name, AxisKind kind, double a, double b) {
  Axis axis;
  axis.name = name;
  axis.kind = kind;
  axis.a = a;
  axis.b = b;
  return axis;
}

SweepPlan basin_plan() {
  SweepPlan plan;
  plan.scenario = "case1";
  plan.set = {"t_end=2"};
  plan.axes = {grid("q0[1]", -1, 1, 3), grid("q0[2]", -1.2, 1.2, 4)};
  plan.controllers = {parse_sweep_controller("paper"), parse_sweep_controller("standard")};
  return plan;
}

std::string message_of(const SweepPlan& plan) {
  try {
    validate_plan(sys(), plan);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("runs are numbered with the last axis fastest and the controller innermost", "[sweep]") {
  const SweepPlan plan = basin_plan();
  const RunEnumeration runs(plan);
  REQUIRE(runs.size() == 3 * 4 * 2);
  const RunPoint first = runs.point(0), second = runs.point(1), third = runs.point(2);
  CHECK(first.values == std::vector<double>{-1, -1.2});
  CHECK(first.controller == 0);
  CHECK(second.values == first.values);
  CHECK(second.controller == 1);
  CHECK(third.values[0] == -1);
  CHECK(third.values[1] == Approx(-0.4));
  const RunPoint last = runs.point(runs.size() - 1);
  CHECK(last.values == std::vector<double>{1, 1.2});  // the grid's ends exactly
  CHECK(last.positions == std::vector<int>{2, 3});
  std::set<std::vector<double>> distinct;
  for (std::size_t i = 0; i < runs.size(); i += 2) distinct.insert(runs.point(i).values);
  CHECK(distinct.size() == 12);
}

TEST_CASE("draws depend on the seed, the axis and the sample only", "[sweep]") {
  SweepPlan plan = basin_plan();
  plan.axes = {sampled("beta_true[1]", AxisKind::Uniform, 0, 0.5),
               sampled("kv", AxisKind::Normal, 20, 2)};
  plan.samples = 2000;
  const RunEnumeration runs(plan);
  REQUIRE(runs.size() == 4000);
  double sum = 0, sum2 = 0;
  for (int s = 0; s < 2000; ++s) {
    const RunPoint p = runs.point(static_cast<std::size_t>(2 * s));
    CHECK(p.sample == s);
    CHECK(p.values[0] >= 0);
    CHECK(p.values[0] < 0.5);
    sum += p.values[1];
    sum2 += p.values[1] * p.values[1];
    // Both controllers of a sample see the same draw; a later call the same too.
    CHECK(runs.point(static_cast<std::size_t>(2 * s + 1)).values == p.values);
  }
  const double mean = sum / 2000, sd = std::sqrt(sum2 / 2000 - mean * mean);
  CHECK(mean == Approx(20).margin(0.2));
  CHECK(sd == Approx(2).margin(0.2));
  CHECK(uniform_draw(1, 0, 7) == uniform_draw(1, 0, 7));
  CHECK(uniform_draw(1, 0, 7) != uniform_draw(2, 0, 7));
  CHECK(uniform_draw(1, 0, 7) != uniform_draw(1, 1, 7));
}

TEST_CASE("a bad plan is refused before any run, naming the axis", "[sweep]") {
  CHECK(message_of(basin_plan()).empty());
  SweepPlan plan = basin_plan();
  plan.axes[0].name = "nope";
  CHECK_THAT(message_of(plan), Catch::Contains("unknown name 'nope'"));
  plan = basin_plan();
  plan.axes[0].b = plan.axes[0].a;
  CHECK_THAT(message_of(plan), Catch::Contains("an empty range"));
  plan = basin_plan();
  plan.axes[0].points = 0;
  CHECK_THAT(message_of(plan), Catch::Contains("a grid of 0 points"));
  plan = basin_plan();
  plan.axes[0].name = "q0";
  CHECK_THAT(message_of(plan), Catch::Contains("sweep one entry"));
  plan = basin_plan();
  plan.axes[0].name = "q0[3]";
  CHECK_THAT(message_of(plan), Catch::Contains("q0 has 2 entries"));
  plan = basin_plan();
  plan.axes[0].name = "q0[0]";
  CHECK_THAT(message_of(plan), Catch::Contains("i = 1, 2"));
  plan = basin_plan();
  plan.axes = {grid("gamma[2]", 0.1, 1, 2), grid("gamma2", 0.1, 1, 2)};
  CHECK_THAT(message_of(plan), Catch::Contains("swept twice"));
  plan = basin_plan();
  plan.samples = 3;
  CHECK_THAT(message_of(plan), Catch::Contains("draws nothing"));
  plan = basin_plan();
  plan.axes.push_back(sampled("kv", AxisKind::Uniform, 1, 1));
  plan.samples = 3;
  CHECK_THAT(message_of(plan), Catch::Contains("an empty range"));
  plan = basin_plan();
  plan.controllers.clear();
  CHECK_THAT(message_of(plan), Catch::Contains("at least one controller"));
}

TEST_CASE("the plan hash names the plan, not how it is run", "[sweep]") {
  SweepPlan plan = basin_plan();
  const std::string hash = plan_hash(sys(), plan);
  CHECK(hash.size() == 16);
  CHECK(plan_hash(sys(), basin_plan()) == hash);
  plan.axes[1].points = 5;
  CHECK(plan_hash(sys(), plan) != hash);
  plan = basin_plan();
  plan.integration.rtol = 1e-8;
  CHECK(plan_hash(sys(), plan) != hash);
}

TEST_CASE("failures are classified by what stopped the run", "[sweep]") {
  CHECK(failure_outcome("q2 = 3.2 left the domain [-3.14159, 3.14159] at t = 1.5; state: x") ==
        Outcome::LeftDomain);
  CHECK(failure_outcome("the loop matrix is singular at t = 2 (reciprocal condition number 0 < "
                        "1e-12); state: x") == Outcome::Singular);
  CHECK(failure_outcome("the loop matrix is ill-conditioned at t = 2") == Outcome::Singular);
  CHECK(failure_outcome("the state is not finite at t = 3; state: x") == Outcome::Diverged);
  CHECK(failure_time("left the domain [-1, 1] at t = 1.25; state: q1 = 0", 9) == 1.25);
  CHECK(failure_time("the integrator gave up after t = 4.5: too many steps", 9) == 4.5);
  CHECK(failure_time("no time here", 9) == 9);
  for (const char* name : {"converged", "settled", "unsettled", "diverged", "left_domain",
                           "singular", "invalid", "error"})
    CHECK(outcome_name(*parse_outcome(name)) == std::string(name));
  CHECK_FALSE(parse_outcome("fine"));
}

TEST_CASE("rows read back exactly, NaN and a quoted reason included", "[sweep]") {
  RecordLayout layout{{"q0[1]", "kv"}, true, {"q1", "q2"}, {"u"}};
  RunRecord r;
  r.index = 41;
  r.controller = "matched";
  r.values = {0.1, 1.0 / 3};
  r.sample = 7;
  r.outcome = Outcome::LeftDomain;
  r.t_outcome = 1.25;
  r.settling_time = std::numeric_limits<double>::quiet_NaN();
  r.settling = {r.settling_time, 0.5};
  r.final_error = 1e-300;
  r.peak_abs_u = {12.5};
  r.integral_square_u = {3};
  r.max_dHd_star_dt = -0.0;
  r.H_d0 = 2;
  r.in_certified = 0;
  r.reason = "q1 = 3 left the domain, \"really\"\nat t = 1.25";
  const std::string line = format_record(layout, r);
  CHECK(line.back() == '\n');
  CHECK(layout.header().size() == 17);
  const RunRecord back = parse_record(layout, line.substr(0, line.size() - 1));
  CHECK(format_record(layout, back) == line);
  CHECK(back.values[1] == 1.0 / 3);
  CHECK(back.reason == "q1 = 3 left the domain, \"really\" at t = 1.25");
  CHECK(std::isnan(back.settling[0]));
  CHECK_THROWS_AS(parse_record(layout, "41,matched,0.1"), std::invalid_argument);
}

TEST_CASE("a run's row does not depend on when or where it is computed", "[sweep]") {
  const SweepContext context(sys(), basin_plan());
  std::vector<std::string> forward, backward(context.runs().size());
  for (std::size_t i = 0; i < context.runs().size(); ++i)
    forward.push_back(format_record(context.layout(), run_one(context, i)));
  for (std::size_t i = context.runs().size(); i-- > 0;)
    backward[i] = format_record(context.layout(), run_one(context, i));
  CHECK(forward == backward);
  // The rows name their run, and every run here reached its end.
  for (std::size_t i = 0; i < forward.size(); ++i) {
    const RunRecord r = parse_record(context.layout(), forward[i].substr(0, forward[i].size() - 1));
    CHECK(r.index == i);
    CHECK((r.outcome == Outcome::Converged || r.outcome == Outcome::Settled ||
           r.outcome == Outcome::Unsettled));
  }
}

TEST_CASE("a run that cannot be set up is a row with its reason", "[sweep]") {
  SweepPlan plan = basin_plan();
  plan.axes = {grid("q0[2]", 3, 4, 2)};  // 4 rad is outside the domain |q2| <= pi
  const SweepContext context(sys(), plan);
  const RunRecord inside = run_one(context, 0);
  const RunRecord outside = run_one(context, 2);
  CHECK(inside.outcome != Outcome::Invalid);
  CHECK(outside.outcome == Outcome::Invalid);
  CHECK_THAT(outside.reason, Catch::Contains("outside the domain"));
  SweepPlan drawn = basin_plan();
  drawn.axes = {sampled("L", AxisKind::Normal, 0, 1)};
  drawn.samples = 4;
  drawn.positive_prm = {0};  // L
  const SweepContext negative(sys(), drawn);
  int invalid = 0;
  for (std::size_t i = 0; i < negative.runs().size(); ++i)
    invalid += run_one(negative, i).outcome == Outcome::Invalid;
  CHECK(invalid > 0);
}

TEST_CASE("an axis over the initial momentum sets q_dot0 = M(q0)^-1 p0", "[sweep]") {
  SweepPlan plan = basin_plan();
  plan.axes = {grid("q0[1]", 0, 2, 2), grid("p0[2]", 0, 0.5, 2)};
  const SweepContext context(sys(), plan);
  const RunPoint point = context.runs().point(6);  // q1 = 2, p2 = 0.5, paper law
  REQUIRE(point.values == std::vector<double>{2, 0.5});
  const RunSetup setup = run_setup(sys(), plan, context.base(), point);
  // M = diag(1, L^2 + q1^2) with L = 0.5: p2 = (0.25 + 4) q2_dot, p1 = q1_dot = 0.
  CHECK(setup.q_dot0[0] == Approx(0).margin(1e-15));
  CHECK(setup.q_dot0[1] == Approx(0.5 / 4.25));
  CHECK(initial_energy(sys(), setup) > initial_energy(sys(), run_setup(sys(), plan,
                                                                        context.base(),
                                                                        context.runs().point(4))));
}

TEST_CASE("the certified estimate holds for the standard controller on the nominal plant",
          "[sweep][certificate]") {
  SweepPlan plan;
  plan.scenario = "case2";
  plan.set = {"beta_true=0,0,0,0", "t_end=150"};
  plan.axes = {grid("q0[1]", -2, 2, 5), grid("q0[2]", -1.5, 1.5, 5)};
  plan.controllers = {parse_sweep_controller("standard")};
  plan.tolerance = 1e-2;
  const SweepContext context(sys(), plan);
  const BasinCertificate& c = context.certificate();
  REQUIRE(c.available);
  // M_d > 0 everywhere on the ball and beam: D is the whole box, and the
  // least V_d on its boundary is on the faces q1 = +-200.
  CHECK(c.whole_box);
  CHECK(std::abs(c.argmin[0]) == 200);
  CHECK(c.c < c.sampled_min);
  CHECK(c.c > 9.5);
  CHECK(c.c < 10.2);
  int inside = 0, near = 0;
  for (std::size_t i = 0; i < context.runs().size(); ++i) {
    const RunRecord r = run_one(context, i);
    REQUIRE(r.in_certified >= 0);
    if (r.in_certified == 0) continue;
    ++inside;
    INFO("run " << i << " from (" << r.values[0] << ", " << r.values[1] << "): " << r.reason);
    // What the certificate proves: the run stays in the domain and ends.
    CHECK((r.outcome == Outcome::Converged || r.outcome == Outcome::Settled ||
           r.outcome == Outcome::Unsettled));
    // Near q* it also converges within t_end.
    if (r.H_d0 < 3) {
      ++near;
      CHECK(r.outcome == Outcome::Converged);
    }
  }
  CHECK(inside >= 15);
  CHECK(near >= 5);
}
