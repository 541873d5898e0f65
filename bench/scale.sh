#!/usr/bin/env bash
# The scaling benchmark of the symbolic core (docs/codegen.md, "Scaling"):
# for the n-link chain (bench/nlink_spec.py, n = 2..6) it measures `idapbc
# check` and `idapbc generate` (wall time and peak memory, GNU time), the
# controller header's size, its -O2 compile time and the adaptive step's
# time per call, and prints a Markdown table. Usage, after scripts/build.sh:
#   bench/scale.sh [build-dir] [max-n]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
max_n=${2:-6}
idapbc=$build/idapbc
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
eigen=$(pkg-config --cflags eigen3)

measure() {  # measure OUT CMD...: wall seconds and peak MiB of CMD into OUT
  /usr/bin/time -f "%e %M" -o "$1" "${@:2}" > /dev/null
}

echo "| n | check [s] | generate [s] | peak memory [MiB] | controller header [kB] | -O2 compile [s] | adaptive step [ns/call] |"
echo "|---|---|---|---|---|---|---|"
for n in $(seq 2 "$max_n"); do
  spec=$work/nlink$n.toml
  python3 bench/nlink_spec.py "$n" > "$spec"
  measure "$work/check.t" "$idapbc" check "$spec"
  measure "$work/gen.t" "$idapbc" generate "$spec" -o "$work/gen$n"
  read -r check_s check_kb < "$work/check.t"
  read -r gen_s gen_kb < "$work/gen.t"
  header=$work/gen$n/nlink${n}_controller.hpp
  sed "s/NLINK/nlink$n/g" bench/scale_step.cpp.in > "$work/step$n.cpp"
  start=$(date +%s.%N)
  g++ -std=c++17 -O2 $eigen -I"$work/gen$n" "$work/step$n.cpp" -o "$work/step$n"
  compile_s=$(echo "$(date +%s.%N) - $start" | bc)
  step_ns=$("$work/step$n")
  peak=$(( (check_kb > gen_kb ? check_kb : gen_kb) / 1024 ))
  printf "| %d | %.2f | %.2f | %d | %.0f | %.1f | %s |\n" "$n" "$check_s" "$gen_s" "$peak" \
    "$(echo "$(stat -c %s "$header") / 1000" | bc -l)" "$compile_s" "$step_ns"
done
