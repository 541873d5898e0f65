#!/usr/bin/env bash
# Configures and builds idapbc into build/ (idempotent). Extra arguments go to
# the CMake configure step, e.g. -DIDAPBC_WERROR=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j "$(nproc)"
