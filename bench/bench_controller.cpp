// ns per call of the ball and beam's adaptive step (u* and the adaptive law
// "paper", split affinely in q_ddot: generated adaptive_paper()), for the
// generated code with and without CSE, the generated C99 code, a careful
// hand-written implementation (bench/hand_ball_and_beam.hpp) and GiNaC's own
// numeric evaluation (subs + evalf) of the expressions the code was generated
// from. Before timing, every variant is checked against GiNaC at the same
// seeded points; a disagreement aborts the benchmark.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "check/verification.hpp"
#include "codegen/function_table.hpp"
#include "spec/spec_loader.hpp"
#include "step_variants.hpp"

namespace {

using Outputs = std::array<double, bench::kStepOutputs>;

/// One call's inputs.
struct State {
  std::array<double, 2> q, q_dot, p;
  std::array<double, 4> beta_hat;
};

/// 64 seeded states in the spec's domain (|q1| <= 20, |q2| <= pi), momenta
/// and velocities in [-2, 2], estimates near the paper's initial ones. The
/// timing loops cycle through them so no variant sees one constant input.
const std::vector<State>& states() {
  static const std::vector<State> all = [] {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> unit(-1, 1);
    std::vector<State> v(64);
    for (State& s : v) {
      s.q = {20 * unit(rng), 3.14 * unit(rng)};
      s.q_dot = {2 * unit(rng), 2 * unit(rng)};
      s.p = {2 * unit(rng), 2 * unit(rng)};
      for (double& b : s.beta_hat) b = 0.3 + 0.2 * unit(rng);
    }
    return v;
  }();
  return all;
}

/// The symbolic adaptive step of the verified spec, as the code generator sees it.
struct Symbolic {
  idapbc::Spec spec;
  idapbc::Verification verification;
  std::vector<GiNaC::ex> entries;  ///< in the order of `Outputs`
};

const Symbolic& symbolic() {
  static const Symbolic s = [] {
    Symbolic r;
    r.spec = idapbc::load_spec(std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml");
    r.verification = idapbc::verify(r.spec);
    for (const idapbc::FunctionSpec& f : idapbc::function_table(r.verification)) {
      if (f.name != "adaptive_paper") continue;
      // Column-major, as the C arrays and Eigen's storage.
      for (const idapbc::FunctionOutput& o : f.outputs)
        for (unsigned j = 0; j < o.value.cols(); ++j)
          for (unsigned i = 0; i < o.value.rows(); ++i) r.entries.push_back(o.value(i, j));
    }
    return r;
  }();
  return s;
}

/// The spec's nominal parameters, gains and gamma as the flat runtime vector.
const std::vector<double>& prm() {
  static const std::vector<double> values = [] {
    const idapbc::Spec& spec = symbolic().spec;
    std::vector<double> v;
    for (const auto* group : {&spec.parameters, &spec.gains})
      for (const idapbc::Constant& c : *group) v.push_back(c.value);
    v.insert(v.end(), spec.gamma.begin(), spec.gamma.end());
    return v;
  }();
  return values;
}

/// GiNaC's numeric evaluation of the step at `x`: substitute, then evalf.
Outputs evaluate_with_ginac(const State& x) {
  const Symbolic& s = symbolic();
  const idapbc::SymbolicModel& m = s.verification.model;
  GiNaC::exmap point;
  for (int i = 0; i < 2; ++i) {
    point[m.q[i]] = x.q[i];
    point[m.q_dot[i]] = x.q_dot[i];
    point[m.p[i]] = x.p[i];
  }
  for (int i = 0; i < 4; ++i) point[m.beta_hat[i]] = x.beta_hat[i];
  std::size_t k = 0;
  for (const GiNaC::ex& c : m.parameters) point[c] = prm()[k++];
  for (const GiNaC::ex& c : m.gains) point[c] = prm()[k++];
  for (const GiNaC::ex& c : m.gamma) point[c] = prm()[k++];
  Outputs out{};
  for (std::size_t i = 0; i < s.entries.size(); ++i)
    out[i] = GiNaC::ex_to<GiNaC::numeric>(s.entries[i].subs(point).evalf()).to_double();
  return out;
}

/// Aborts unless `step` agrees with GiNaC at every state, to 1e-12 relative
/// (absolute below 1).
void require_agreement(const char* name, bench::StepFunction step) {
  if (symbolic().entries.size() != bench::kStepOutputs) {
    std::fprintf(stderr, "adaptive_paper has %zu entries, expected %d\n", symbolic().entries.size(),
                 bench::kStepOutputs);
    std::abort();
  }
  for (const State& x : states()) {
    const Outputs want = evaluate_with_ginac(x);
    Outputs got{};
    step(x.q.data(), x.q_dot.data(), x.p.data(), x.beta_hat.data(), prm().data(), got.data());
    for (int i = 0; i < bench::kStepOutputs; ++i)
      if (!(std::abs(got[i] - want[i]) <= 1e-12 * std::max(1.0, std::abs(want[i])))) {
        std::fprintf(stderr, "%s disagrees with GiNaC: entry %d is %.17g, GiNaC says %.17g\n",
                     name, i, got[i], want[i]);
        std::abort();
      }
  }
}

void time_step(benchmark::State& state, const char* name, bench::StepFunction step) {
  require_agreement(name, step);
  const std::vector<State>& xs = states();
  const double* parameters = prm().data();
  Outputs out{};
  std::size_t i = 0;
  for (auto _ : state) {
    const State& x = xs[i++ & 63];
    step(x.q.data(), x.q_dot.data(), x.p.data(), x.beta_hat.data(), parameters, out.data());
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_step_generated_cse(benchmark::State& s) { time_step(s, "generated (CSE)", bench::step_generated_cse); }
void BM_step_generated_no_cse(benchmark::State& s) {
  time_step(s, "generated (--no-cse)", bench::step_generated_no_cse);
}
void BM_step_generated_c(benchmark::State& s) { time_step(s, "generated C99 (CSE)", bench::step_generated_c); }
void BM_step_hand(benchmark::State& s) { time_step(s, "hand-written", bench::step_hand); }

void BM_step_ginac(benchmark::State& state) {
  const std::vector<State>& xs = states();
  std::size_t i = 0;
  for (auto _ : state) {
    Outputs out = evaluate_with_ginac(xs[i++ & 63]);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_step_hand);
BENCHMARK(BM_step_generated_cse);
BENCHMARK(BM_step_generated_no_cse);
BENCHMARK(BM_step_generated_c);
BENCHMARK(BM_step_ginac)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
