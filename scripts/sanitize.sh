#!/usr/bin/env bash
# Builds idapbc and the unit and end-to-end tests with AddressSanitizer and
# UBSan (undefined behaviour fails the test) in build-sanitize/
# (scripts/sanitize-build.sh) and runs those two tiers but their slow tests.
# The golden and slow tiers run in the Release build (scripts/test.sh): the
# golden tier compiles the generated code, whose subject is the compilers,
# and under the sanitizers it would double the build.
#   scripts/sanitize.sh [extra ctest arguments, e.g. -R test_spec]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-$(nproc)}
tiers='^(unit|e2e)$'
# Set before the build, which runs idapbc too (help2man). LeakSanitizer
# suppressions, each with its reason: tests/lsan.supp (by module, so ASan's
# fast unwinding, its default, is enough).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Configure first, so that ctest can list the tiers' tests; every Catch2
# test is a target of its own name, the other tests run idapbc.
./scripts/sanitize-build.sh
# The `slow` ones (the simulate end-to-end runs, the repeatability runs) stay
# in the Release build too: under the sanitizers test_simulate_edges alone
# took two minutes of CI's critical path; the runtime they drive runs under
# the sanitizers in the test_runtime_* unit tests and test_cli_sweep.
mapfile -t targets < <(./scripts/test-targets.sh build-sanitize -L "$tiers" -LE slow)
command -v help2man >/dev/null && targets+=(idapbc_man)  # install_scratch installs the man page
./scripts/sanitize-build.sh "${targets[@]}"
ctest --test-dir build-sanitize --output-on-failure -j "$jobs" -L "$tiers" -LE slow "$@"
