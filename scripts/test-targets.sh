#!/usr/bin/env bash
# Prints the build targets that the tests selected by the given ctest
# arguments need, one per line: every Catch2 test is a target of its own name
# (tests/CMakeLists.txt), and every other test runs the `idapbc` program.
# Lets a CI build compile only the tests it runs (scripts/test.sh,
# scripts/sanitize.sh).
#   scripts/test-targets.sh BUILD_DIR [ctest selection, e.g. -L golden -LE slow]
set -euo pipefail
dir=$1
shift
echo idapbc
ctest --test-dir "$dir" -N "$@" | sed -n 's/^ *Test *#[0-9]*: \(test_[A-Za-z0-9_]*\)$/\1/p'
