#include "sweep_engine.hpp"

#include <cmath>
#include <exception>
#include <limits>

#include "metrics.hpp"
#include "simulate.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace {

// Rows are only folded into the metrics.
class DiscardRows : public RowSink {
 public:
  void add(const double*) override {}
};

// The certificate speaks of the standard controller on the nominal plant
// (beta_true = 0), continuously controlled, with the parameters it was
// computed for.
bool certificate_applies(const SweepContext& context, const RunSetup& setup,
                         Controller controller) {
  const BasinCertificate& c = context.certificate();
  if (!c.available || controller != Controller::Standard || setup.prm != c.prm) return false;
  for (double beta : setup.beta_true)
    if (beta != 0) return false;
  return !setup.hardware.firmware() &&
         !(run_integration(context.plan().integration, setup).rate_hz > 0);
}

}  // namespace

RecordLayout record_layout(const idapbc_system& system, const SweepPlan& plan) {
  RecordLayout layout;
  for (const Axis& axis : plan.axes) layout.axes.push_back(axis.name);
  layout.samples = plan.samples > 0;
  for (int i = 0; i < system.n; ++i) layout.coordinates.emplace_back(system.coordinates[i].name);
  for (int j = 0; j < system.m; ++j) layout.inputs.emplace_back(system.inputs[j].name);
  return layout;
}

SweepContext::SweepContext(const idapbc_system& system, SweepPlan plan)
    : system_(system),
      plan_(std::move(plan)),
      base_((validate_plan(system, plan_), plan_base_setup(system, plan_))),
      runs_(plan_),
      layout_(record_layout(system, plan_)),
      certificate_(certify_basin(system, base_.prm)) {}

double initial_energy(const idapbc_system& system, const RunSetup& setup) {
  const int n = system.n;
  std::vector<double> p(n), y(system.m), grad(n), md_inv_p(n);
  system.momentum(setup.q0.data(), setup.q_dot0.data(), setup.prm.data(), p.data());
  double H = 0;
  system.energy(setup.q0.data(), p.data(), setup.prm.data(), &H, y.data(), grad.data(),
                md_inv_p.data());
  return H;
}

RunRecord run_one(const SweepContext& context, std::size_t index) {
  const SweepPlan& plan = context.plan();
  const RunPoint point = context.runs().point(index);
  RunRecord r;
  r.index = index;
  r.controller =
      sweep_controller_name(plan.controllers[static_cast<std::size_t>(point.controller)]);
  r.values = point.values;
  r.sample = point.sample;
  const auto fail = [&](Outcome outcome, const std::string& reason) {
    r.outcome = outcome;
    r.t_outcome = r.settling_time = r.final_error = r.max_dHd_star_dt = r.H_d0 = kNaN;
    r.settling.assign(context.layout().coordinates.size(), kNaN);
    r.peak_abs_u.assign(context.layout().inputs.size(), kNaN);
    r.integral_square_u = r.peak_abs_u;
    r.reason = reason;
    return r;
  };
  try {
    RunSetup run;
    try {
      run = run_setup(context.system(), plan, context.base(), point);
    } catch (const UserError& e) {
      return fail(Outcome::Invalid, e.what());
    }
    const Controller controller =
        plan.controllers[static_cast<std::size_t>(point.controller)].controller;
    DiscardRows discard;
    const RunResult result = simulate(context.system(), run, controller, plan.integration, discard);
    const Classification c = classify_run(result, run.t_end, plan.tolerance);
    const RunMetrics& m = result.metrics;
    r.outcome = c.outcome;
    r.t_outcome = c.time;
    r.settling_time = 0;
    for (const CoordinateMetrics& q : m.coordinates) {
      r.settling.push_back(q.settling.time);
      r.settling_time = std::isnan(q.settling.time) || std::isnan(r.settling_time)
                            ? kNaN
                            : std::max(r.settling_time, q.settling.time);
    }
    r.final_error = m.final_error;
    for (const InputMetrics& u : m.inputs) {
      r.peak_abs_u.push_back(u.peak_abs);
      r.integral_square_u.push_back(u.integral_square);
    }
    r.max_dHd_star_dt = m.max_dHd_star_dt;
    r.H_d0 = initial_energy(context.system(), run);
    if (certificate_applies(context, run, controller))
      r.in_certified = r.H_d0 < context.certificate().c ? 1 : 0;
    r.reason = result.integration.failure;
    return r;
  } catch (const UserError& e) {
    return fail(Outcome::Invalid, e.what());
  } catch (const std::exception& e) {
    return fail(Outcome::Error, e.what());
  }
}

}  // namespace idapbc::runtime
