#!/usr/bin/env bash
# Configures the sanitizer build in build-sanitize/ (clang, AddressSanitizer
# and UBSan, -DIDAPBC_FUZZ=ON so the libFuzzer harnesses are in it too) and
# builds the given targets. Shared by scripts/sanitize.sh and scripts/fuzz.sh.
#   scripts/sanitize-build.sh [TARGET...]   (no target: configure only)
# -O1 -gline-tables-only: the sanitizers' reports keep file:line, and the
# build costs a quarter of GCC's -O2 -g with the same sanitizers (README,
# "Testing").
set -euo pipefail
cd "$(dirname "$0")/.."
flags="-O1 -gline-tables-only -DNDEBUG"
CC=${SANITIZE_CC:-clang} CXX=${SANITIZE_CXX:-clang++} \
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" \
        -DIDAPBC_FUZZ=ON -DIDAPBC_BUILD_BENCH=OFF -DIDAPBC_WERROR=ON -DIDAPBC_UNITY_BUILD=ON \
        >/dev/null
[ $# -eq 0 ] || cmake --build build-sanitize -j "${JOBS:-$(nproc)}" --target "$@"
