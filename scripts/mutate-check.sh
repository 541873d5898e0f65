#!/usr/bin/env bash
# Runs `idapbc check` on COUNT mutated copies of the shipped specs (seeds 1 to
# COUNT, scripts/mutate-spec.awk, the same specs on every run) with a limit of
# TIMEOUT seconds of CPU time each (ulimit -t: a shared, loaded machine does
# not turn a slow start into a hang; ten times that in wall-clock time catches
# a process that waits without computing), and sorts the outcomes by exit code. 0 (pass), 1 (a check
# failed) and 2 (bad input) are fine; 3 (internal error), a signal (a crash)
# or the time limit (a hang) are findings: each is kept, with its output, in
# OUT/findings/ and makes this script exit 1.
#   scripts/mutate-check.sh [IDAPBC]      (default build/idapbc)
#   COUNT=2000 TIMEOUT=60 JOBS=1 OUT=build/mutate-check scripts/mutate-check.sh
# COMMAND=generate runs `idapbc generate SPEC -o DIR` (C++, then C) instead,
# which also puts every spec that verifies through the code generator's
# passes; the written files are removed.
# docs/hardening.md has the last run's numbers.
set -euo pipefail
cd "$(dirname "$0")/.."
idapbc=$(realpath "${1:-build/idapbc}")
count=${COUNT:-2000}
limit=${TIMEOUT:-60}
command=${COMMAND:-check}
case $command in
  check|generate) ;;
  *) echo "mutate-check: COMMAND must be check or generate, not '$command'" >&2; exit 2 ;;
esac
out=${OUT:-build/mutate-check}
specs=(systems/*.toml)
rm -rf "$out"
mkdir -p "$out/specs" "$out/findings"

# One mutated spec: writes it, checks it and prints "<seed> <outcome> <exit code>".
check_one() {
  local seed=$1 base=${specs[$(($1 % ${#specs[@]}))]}
  # A name of its own, so that no two mutated specs share a cache entry.
  local spec=$out/specs/m$seed.toml
  awk -v seed="$seed" -f scripts/mutate-spec.awk "$base" > "$spec"
  local rc=0
  if [ "$command" = generate ]; then
    (ulimit -t "$limit"
     timeout -k 5 $((10 * limit)) "$idapbc" generate "$spec" -o "$out/specs/m$seed.gen" &&
       exec timeout -k 5 $((10 * limit)) "$idapbc" generate "$spec" -o "$out/specs/m$seed.gen/c" \
         --target c) > "$out/specs/m$seed.out" 2>&1 || rc=$?
    rm -rf "$out/specs/m$seed.gen"
  else
    (ulimit -t "$limit"; exec timeout -k 5 $((10 * limit)) "$idapbc" check "$spec") \
      > "$out/specs/m$seed.out" 2>&1 || rc=$?
  fi
  local outcome
  case $rc in
    0) outcome=pass ;;
    1) outcome=failed ;;
    2) outcome=bad-input ;;
    3) outcome=internal-error ;;
    124|137|152) outcome=timeout ;;  # wall clock, killed, SIGXCPU (the CPU limit)
    *) if [ "$rc" -gt 128 ]; then outcome=signal; else outcome=other; fi ;;
  esac
  case $outcome in
    pass|failed|bad-input) rm -f "$spec" "$out/specs/m$seed.out" ;;
    *) mv "$spec" "$out/specs/m$seed.out" "$out/findings/" ;;
  esac
  echo "$seed $outcome $rc $(basename "$base")"
}
export -f check_one
export out limit idapbc command
export specs_list="${specs[*]}"

start=$(date +%s)
seq 1 "$count" | xargs -P "${JOBS:-1}" -I{} bash -c 'specs=($specs_list); check_one {}' \
  > "$out/outcomes.txt"
elapsed=$(( $(date +%s) - start ))

echo "mutate-check: idapbc $command on $count mutated specs of ${specs[*]} in ${elapsed} s" \
  "(limit ${limit} s of CPU each)"
awk '{ n[$2]++ } END { for (k in n) printf "  %-15s %d\n", k, n[k] }' "$out/outcomes.txt" | sort
findings=$(awk '$2 != "pass" && $2 != "failed" && $2 != "bad-input"' "$out/outcomes.txt" | wc -l)
if [ "$findings" -gt 0 ]; then
  echo "mutate-check: $findings findings in $out/findings/:"
  awk '$2 != "pass" && $2 != "failed" && $2 != "bad-input" { print "  m" $1 ".toml: " $2 " (exit " $3 ")" }' \
    "$out/outcomes.txt"
  exit 1
fi
