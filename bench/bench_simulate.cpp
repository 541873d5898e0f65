// Speed of `idapbc simulate` on the shipped ball and beam (issue 4, "Speed"):
// the paper's case 1 (100 s, both controllers, continuous control, the
// default tolerances and 0.01 s output grid; target under 20 ms, issue 9: under
// 5 ms) with each integration method and with the settings that end where the
// default ends, and the sampled-data mode in controller samples per second.
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "builtin_systems.hpp"
#include "run_setup.hpp"
#include "simulate.hpp"

namespace {

using namespace idapbc::runtime;

const idapbc_system& ball_and_beam() {
  for (idapbc_system_fn entry : idapbc::builtin_systems())
    if (std::strcmp(entry()->name, "ball_and_beam") == 0) return *entry();
  throw std::runtime_error("ball_and_beam is not among the shipped systems");
}

RunSetup case1() {
  const idapbc_system& sys = ball_and_beam();
  return scenario_setup(sys, find_scenario(sys, "case1"));
}

void require_ok(benchmark::State& state, const RunResult& run) {
  if (run.integration.failed) state.SkipWithError(run.integration.failure.c_str());
}

constexpr Integrator kMethods[] = {Integrator::Dopri5, Integrator::Rosenbrock4, Integrator::Cvode};

IntegrationOptions with_method(std::int64_t method) {
  IntegrationOptions options;
  options.method = kMethods[method];
  return options;
}

// The settings compared for speed at equal final states (docs/codegen.md,
// "Integrators"): each ends every run of the paper's cases 1-3 within 1e-6 of
// dopri5 at the default rtol 1e-9, atol 1e-12 (test_runtime_steppers).
struct Setting {
  const char* label;
  Integrator method;
  double rtol, atol;
};
constexpr Setting kSettings[] = {
    {"dopri5 1e-9/1e-12 (default)", Integrator::Dopri5, 1e-9, 1e-12},
    {"dopri5 1e-9/1e-10", Integrator::Dopri5, 1e-9, 1e-10},
    {"rosenbrock4 1e-9/1e-12", Integrator::Rosenbrock4, 1e-9, 1e-12},
    {"rosenbrock4 1e-8/3e-9 (fast)", Integrator::Rosenbrock4, 1e-8, 3e-9},
    {"cvode 1e-11/1e-12", Integrator::Cvode, 1e-11, 1e-12},
};

IntegrationOptions with_setting(std::int64_t index) {
  const Setting& s = kSettings[index];
  IntegrationOptions options;
  options.method = s.method;
  options.rtol = s.rtol;
  options.atol = s.atol;
  return options;
}

// Rows folded into the metrics and dropped, as a sweep does.
class DiscardRows : public RowSink {
 public:
  void add(const double*) override {}
};

// Steps, right-hand sides and Jacobians per run, as counters.
void count(benchmark::State& state, const RunResult& run) {
  state.counters["steps"] = static_cast<double>(run.integration.steps);
  state.counters["rhs"] = static_cast<double>(run.integration.rhs_evaluations);
  state.counters["jac"] = static_cast<double>(run.integration.jacobian_evaluations);
}

// Case 1, 100 s, adaptive then standard: what `idapbc simulate ... --scenario
// case1 --no-plot` integrates (without the CSV and JSON writing), with each
// integration method (the argument: dopri5, rosenbrock4, cvode).
void BM_Case1BothControllers(benchmark::State& state) {
  const idapbc_system& sys = ball_and_beam();
  const RunSetup setup = case1();
  const IntegrationOptions options = with_method(state.range(0));
  state.SetLabel(integrator_name(options.method));
  for (auto _ : state) {
    for (Controller c : {Controller::Adaptive, Controller::Standard}) {
      const RunResult run = simulate(sys, setup, c, options);
      require_ok(state, run);
      benchmark::DoNotOptimize(run.metrics.final_error);
    }
  }
}
BENCHMARK(BM_Case1BothControllers)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// One controller of case 1 at a time, to see which one costs (arguments:
// controller, setting of kSettings), with the counts of one run.
void BM_Case1OneController(benchmark::State& state) {
  const idapbc_system& sys = ball_and_beam();
  const RunSetup setup = case1();
  const Controller c = state.range(0) == 0 ? Controller::Adaptive : Controller::Standard;
  const IntegrationOptions options = with_setting(state.range(1));
  state.SetLabel(fmt::format("{} {}", controller_name(c), kSettings[state.range(1)].label));
  for (auto _ : state) {
    const RunResult run = simulate(sys, setup, c, options);
    require_ok(state, run);
    count(state, run);
    benchmark::DoNotOptimize(run.metrics.final_error);
  }
}
BENCHMARK(BM_Case1OneController)
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4}})
    ->Unit(benchmark::kMillisecond);

// Case 1, both controllers, with each setting of kSettings (the argument),
// the rows kept as `simulate` keeps them (second argument 0) or only folded
// into the metrics as a sweep does (1). The ratios to the default setting in
// one run are what docs/codegen.md reports.
void BM_Case1Settings(benchmark::State& state) {
  const idapbc_system& sys = ball_and_beam();
  const RunSetup setup = case1();
  const IntegrationOptions options = with_setting(state.range(0));
  const bool streamed = state.range(1) == 1;
  state.SetLabel(fmt::format("{}{}", kSettings[state.range(0)].label,
                             streamed ? ", rows streamed" : ""));
  std::size_t steps = 0;
  for (auto _ : state) {
    steps = 0;
    for (Controller c : {Controller::Adaptive, Controller::Standard}) {
      DiscardRows discard;
      const RunResult run = streamed ? simulate(sys, setup, c, options, discard)
                                     : simulate(sys, setup, c, options);
      require_ok(state, run);
      steps += run.integration.steps;
      benchmark::DoNotOptimize(run.metrics.final_error);
    }
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Case1Settings)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// Sampled-data adaptive control of case 1 at 1 kHz: items are controller
// samples (100 000 per run), so items_per_second is samples per second.
void BM_SampledData1kHz(benchmark::State& state) {
  const idapbc_system& sys = ball_and_beam();
  const RunSetup setup = case1();
  IntegrationOptions options = with_method(state.range(0));
  state.SetLabel(integrator_name(options.method));
  options.rate_hz = 1000;
  for (auto _ : state) {
    const RunResult run = simulate(sys, setup, Controller::Adaptive, options);
    require_ok(state, run);
    benchmark::DoNotOptimize(run.metrics.final_error);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(setup.t_end * 1000));
}
BENCHMARK(BM_SampledData1kHz)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
