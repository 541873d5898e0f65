// Wall time of the generator's pipeline on the ball and beam, through the
// library: `idapbc check` (load + verify; issue 2 asks for < 0.5 s) and
// `idapbc generate` (rendering every file of both targets, with and without
// CSE, from a verified design).
#include <benchmark/benchmark.h>

#include <string>

#include "check/verification.hpp"
#include "codegen/generate.hpp"
#include "spec/spec_loader.hpp"

namespace {

const std::string& spec_path() {
  static const std::string path = std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml";
  return path;
}

void BM_check(benchmark::State& state) {
  for (auto _ : state) {
    const idapbc::Spec spec = idapbc::load_spec(spec_path());
    const idapbc::Verification v = idapbc::verify(spec);
    if (!v.report.passed()) state.SkipWithError("ball_and_beam.toml does not verify");
    benchmark::DoNotOptimize(&v);
  }
}

void BM_generate(benchmark::State& state, idapbc::Target target, bool cse) {
  const idapbc::Spec spec = idapbc::load_spec(spec_path());
  const idapbc::Verification v = idapbc::verify(spec);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto files = idapbc::generate_files(spec, v, {target, cse});
    for (const auto& f : files) bytes += f.text.size();
    benchmark::DoNotOptimize(files.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

}  // namespace

BENCHMARK(BM_check)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_generate, cpp_cse, idapbc::Target::Cpp, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_generate, cpp_no_cse, idapbc::Target::Cpp, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_generate, c_cse, idapbc::Target::C, true)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
