#!/usr/bin/env bash
# Sets up a fresh machine (Debian packages), builds with warnings as errors
# and runs every test. This is the README's test command and what CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh -DIDAPBC_WERROR=ON
ctest --test-dir build --output-on-failure -j "$(nproc)"
