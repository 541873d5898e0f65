#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UBSan (-DIDAPBC_SANITIZE=ON,
# undefined behaviour fails the test) in build-sanitize/ and runs the unit and
# end-to-end tests; the golden tests (regenerating every shipped system) and
# the doc and downstream tests are left out: they exercise the same code as the
# end-to-end tests and take most of the time.
#   scripts/sanitize.sh [extra ctest arguments, e.g. -R test_spec]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-$(nproc)}
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIDAPBC_SANITIZE=ON \
      -DIDAPBC_BUILD_BENCH=OFF -DIDAPBC_WERROR=ON >/dev/null
cmake --build build-sanitize -j "$jobs"
# LeakSanitizer suppressions, each with its reason: tests/lsan.supp.
# Slow unwinding, 10 frames: the suppressions match by a frame inside libcln,
# which has no frame pointers.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:fast_unwind_on_malloc=0:malloc_context_size=10}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir build-sanitize --output-on-failure -j "$jobs" \
      -E '^(golden_|doc_|downstream$)' "$@"
