#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz in the sanitizer build
# (build-sanitize/, clang, ASan and UBSan: scripts/sanitize-build.sh) and runs
# each for RUNS executions (default 200000) on the seed corpus:
# tests/fuzz/corpus/<harness>, the past findings tests/fuzz/regressions/<harness>
# and, for the spec loader, the shipped specs and tests/data.
# New inputs go to build-sanitize/fuzz/corpus/<harness>, crashes, timeouts
# and out-of-memory cases to build-sanitize/fuzz/artifacts/; each one found
# must become a regression case in tests/fuzz/regressions/ (README.md there).
#   RUNS=1000000 scripts/fuzz.sh [spec|expression]...
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-200000}
./scripts/sanitize-build.sh fuzz_spec_loader fuzz_expression
work=build-sanitize/fuzz
mkdir -p "$work/artifacts"
# Leaks are checked (LeakSanitizer, per input), with the suppressions of
# tests/lsan.supp.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp:print_suppressions=0}
status=0
for h in ${@:-spec expression}; do
  case $h in
    spec) harness=fuzz_spec_loader ;;
    expression) harness=fuzz_expression ;;
    *) echo "fuzz.sh: unknown harness '$h' (spec or expression)" >&2; exit 2 ;;
  esac
  seeds=(tests/fuzz/corpus/"$h")
  [ -d tests/fuzz/regressions/"$h" ] && seeds+=(tests/fuzz/regressions/"$h")
  [ "$h" = spec ] && seeds+=(systems tests/data tests/data/bad)
  mkdir -p "$work/corpus/$h"
  echo "== $harness: $runs runs"
  # -timeout: any input slower than 10 s is a hang; -rss_limit_mb and
  # -malloc_limit_mb: any input needing 2 GB is unbounded work. -seed: the
  # same runs every time (CI), unless SEED says otherwise.
  build-sanitize/tests/fuzz/"$harness" -runs="$runs" -seed="${SEED:-1}" -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/$h-" "$work/corpus/$h" "${seeds[@]}" || status=$?
done
exit $status
