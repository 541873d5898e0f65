#!/usr/bin/env bash
# Sets up a fresh machine (Debian packages) and runs every test once, each in
# the build where it tells the most:
#   - a Release build with warnings as errors (GCC, as users build): the
#     program, the benchmarks (compiled, not run) and the golden and slow
#     tiers, which compile the generated code and run long simulations;
#   - the unit and end-to-end tiers under AddressSanitizer and UBSan (clang,
#     scripts/sanitize.sh), then each fuzzer for a fixed number of runs.
# This is the README's test command and what CI runs (the README's table has
# what each step costs). `ctest --test-dir build` after scripts/build.sh runs
# every tier in one build.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
release_tiers='^(golden|slow)$'
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DIDAPBC_WERROR=ON >/dev/null
mapfile -t targets < <(./scripts/test-targets.sh build -L "$release_tiers")
cmake --build build -j "$(nproc)" --target idapbc_benchmarks "${targets[@]}"
ctest --test-dir build --output-on-failure -j "$(nproc)" -L "$release_tiers"
./scripts/sanitize.sh
# The same seed every time (fuzz.sh), so a CI failure reproduces.
RUNS=${FUZZ_SPEC_RUNS:-20000} ./scripts/fuzz.sh spec
RUNS=${FUZZ_EXPRESSION_RUNS:-100000} ./scripts/fuzz.sh expression
