#!/usr/bin/env bash
# The sweep target of issue 9 ("Speed"): an N x N grid of initial (q1, q2) of
# the ball and beam's case 1 (systems/sweeps/ball_and_beam_case1_basin.toml's
# box; both controllers of that plan by default, 2 N^2 runs of 100 s), with 2
# threads in one process and with 2 MPI ranks of 1 thread, for each
# integrator setting given. Prints wall and CPU time (GNU time) and runs per
# second per line and checks that the two ways write the same files byte for
# byte. Usage, after building idapbc:
#   bench/sweep_grid.sh [build-dir] [N] [SETTING...]
# N defaults to 101 (the issue's grid); a SETTING is "integrator:rtol:atol",
# default "rosenbrock4:1e-8:3e-9" (docs/sweeps.md, "Speed"); "default" is
# the plan without integrator keys (dopri5, rtol 1e-9, atol 1e-12).
# CONTROLLERS (default "paper standard") picks the controllers of the plan;
# CONTROLLERS=paper gives the N^2 runs of the issue's count.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
n=${2:-101}
shift $(( $# > 2 ? 2 : $# ))
settings=("$@")
read -r -a controllers <<< "${CONTROLLERS:-paper standard}"
[ ${#settings[@]} -gt 0 ] || settings=("rosenbrock4:1e-8:3e-9")
idapbc=$build/idapbc
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

echo "| setting | runs | way | wall [s] | CPU user+sys [s] | runs/s (wall) |"
echo "|---|---:|---|---:|---:|---:|"
for setting in "${settings[@]}"; do
  plan=$work/plan.toml
  {
    echo 'scenario = "case1"'
    printf 'controllers = [%s]\n' "$(printf '"%s", ' "${controllers[@]}" | sed 's/, $//')"
    echo 'tolerance = 0.01'
    if [ "$setting" != default ]; then
      IFS=: read -r method rtol atol <<< "$setting"
      echo "integrator = \"$method\""
      echo "rtol = $rtol"
      echo "atol = $atol"
    fi
    echo '[[axis]]'
    echo 'name = "q0[1]"'
    echo "grid = [-1, 1, $n]"
    echo '[[axis]]'
    echo 'name = "q0[2]"'
    echo "grid = [-1.6, 1.6, $n]"
  } > "$plan"
  runs=$(( ${#controllers[@]} * n * n ))
  for way in threads2 mpi2; do
    out=$work/$way
    rm -rf "$out"
    cmd=("$idapbc" sweep systems/ball_and_beam.toml --plan "$plan" --out "$out" --no-plot)
    if [ $way = threads2 ]; then
      cmd+=(--threads 2)
    else
      cmd=(mpirun -n 2 --oversubscribe "${cmd[@]}" --threads 1)
    fi
    /usr/bin/time -f "%e %U %S" -o "$work/time" "${cmd[@]}" < /dev/null > /dev/null
    read -r wall user sys < "$work/time"
    cpu=$(echo "$user + $sys" | bc)
    rate=$(echo "scale=1; $runs / $wall" | bc)
    echo "| $setting | $runs | $way | $wall | $cpu | $rate |"
  done
  for file in runs.csv summary.json sweep.json; do
    cmp -s "$work/threads2/$file" "$work/mpi2/$file" ||
      { echo "$setting: $file differs between 2 threads and 2 ranks" >&2; exit 1; }
  done
done
