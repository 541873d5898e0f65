#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs the main job: ball and beam, the
# seed paper's case 1, adaptive and standard IDA-PBC side by side. Results
# (CSV, summary.json, PNG figures) land in results/ball_and_beam/case1/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
./build/idapbc check systems/ball_and_beam.toml
./build/idapbc simulate systems/ball_and_beam.toml --scenario case1 "$@"
echo "paper-case: results in results/ball_and_beam/case1/ (adaptive.csv, standard.csv, summary.json, *.png)"
