#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang (ASan, UBSan) in
# build-fuzz/ and runs each for RUNS executions (default 200000) on the seed
# corpus: tests/fuzz/corpus/<harness>, the shipped specs and tests/data.
# New inputs go to build-fuzz/corpus/<harness>, crashes, timeouts and
# out-of-memory cases to build-fuzz/artifacts/; each one found must become a
# regression case in tests/data/bad/ with a test.
#   RUNS=1000000 scripts/fuzz.sh [spec|expression]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-200000}
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIDAPBC_FUZZ=ON \
  -DIDAPBC_BUILD_TESTS=OFF -DIDAPBC_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "${JOBS:-$(nproc)}" --target fuzz_spec_loader fuzz_expression
mkdir -p build-fuzz/artifacts
# Slow unwinding, 10 frames: the suppressions of tests/lsan.supp match by a
# frame inside libcln, which has no frame pointers.
export ASAN_OPTIONS=${ASAN_OPTIONS:-fast_unwind_on_malloc=0:malloc_context_size=10}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp:print_suppressions=0}
status=0
for which in "${@:-spec expression}"; do
  for h in $which; do
    harness=$([ "$h" = spec ] && echo fuzz_spec_loader || echo fuzz_expression)
    seeds=(tests/fuzz/corpus/"$h")
    [ "$h" = spec ] && seeds+=(systems tests/data tests/data/bad)
    mkdir -p build-fuzz/corpus/"$h"
    echo "== $harness: $runs runs"
    # -timeout: any input slower than 10 s is a hang; -rss_limit_mb and
    # -malloc_limit_mb: any input needing 2 GB is unbounded work.
    build-fuzz/tests/fuzz/"$harness" -runs="$runs" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix=build-fuzz/artifacts/"$h"- \
      build-fuzz/corpus/"$h" "${seeds[@]}" || status=$?
  done
done
exit $status
