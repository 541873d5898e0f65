#!/usr/bin/env bash
# Builds idapbc and the unit and end-to-end tests with AddressSanitizer and
# UBSan (undefined behaviour fails the test) in build-sanitize/
# (scripts/sanitize-build.sh) and runs those two tiers but their slow tests. The golden tier
# (regenerating and compiling every shipped system) stays in the normal
# build: it exercises the same code as the end-to-end tests and would double
# the build.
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
# in the normal build too: under the sanitizers test_simulate_edges alone
# took two minutes of CI's critical path; the runtime they drive runs under
# the sanitizers in the test_runtime_* unit tests and test_cli_sweep.
mapfile -t tests < <(ctest --test-dir build-sanitize -N -L "$tiers" -LE slow |
                     sed -n 's/^ *Test *#[0-9]*: \(test_[A-Za-z0-9_]*\)$/\1/p')
extra=()
command -v help2man >/dev/null && extra+=(idapbc_man)  # install_scratch installs the man page
./scripts/sanitize-build.sh idapbc "${extra[@]}" "${tests[@]}"
# cortex_m4_build is left out: its subject is the ARM cross compiler (it
# passed its 600 s timeout in a sanitizer run on a loaded machine);
# `idapbc generate` runs under the sanitizers in test_cli_generate and
# cli_generate_exit_codes.
ctest --test-dir build-sanitize --output-on-failure -j "$jobs" -L "$tiers" -LE slow \
      -E '^cortex_m4_build$' "$@"
