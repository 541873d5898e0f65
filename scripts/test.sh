#!/usr/bin/env bash
# Sets up a fresh machine (Debian packages), builds with warnings as errors
# and runs every test; then the unit and end-to-end tiers again under
# AddressSanitizer and UBSan, and each fuzzer for a fixed number of runs.
# This is the README's test command and what CI runs (the README's table
# has what each step costs).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh -DIDAPBC_WERROR=ON
ctest --test-dir build --output-on-failure -j "$(nproc)"
./scripts/sanitize.sh
# The same seed every time (fuzz.sh), so a CI failure reproduces.
RUNS=${FUZZ_SPEC_RUNS:-20000} ./scripts/fuzz.sh spec
RUNS=${FUZZ_EXPRESSION_RUNS:-100000} ./scripts/fuzz.sh expression
