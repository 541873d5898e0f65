#!/usr/bin/env bash
# Instructions per call of the ball and beam's adaptive step (adaptive_paper:
# u* and the "paper" law split affinely in q_ddot), generated against
# hand-written, counted by valgrind's callgrind: reproducible on a loaded
# machine, unlike times. Builds bench/callgrind_step.cpp with the variants of
# bench_controller (the committed generated/ball_and_beam C++ header and C99
# file, bench/hand_ball_and_beam.hpp) at -O3, as CMake's Release does.
#
#   bench/callgrind_step.sh [CALLS]     (default 10000; CXX, CC as usual)
#
# Prints instructions per call of each variant and the ratios to the
# hand-written step; exits 1 when the generated C++ step needs more
# instructions than the hand-written one. The generated variants fill their
# Params struct from the flat parameter array at every call (the runtime's
# convention, runtime/system_abi.h); the last line shows the generated C++
# step with Params filled once, as firmware would hold them.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
calls="${1:-10000}"
cxx="${CXX:-c++}"
cc="${CC:-cc}"
dir="${BALL_AND_BEAM_DIR:-$root/generated/ball_and_beam}"  # or another generated copy
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

flags=(-O3 -DNDEBUG)
eigen="$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)"
# shellcheck disable=SC2086  # pkg-config's flags are words
"$cxx" -std=c++17 "${flags[@]}" $eigen -I"$root/bench" -I"$dir" \
  -DBENCH_STEP_FUNCTION=step_generated_cse -c "$root/bench/step_generated.cpp" -o "$work/gen.o"
"$cxx" -std=c++17 "${flags[@]}" -I"$root/bench" -I"$dir/c" \
  -c "$root/bench/step_generated_c.cpp" -o "$work/gen_c_wrap.o"
"$cc" -std=c99 "${flags[@]}" -I"$dir/c" \
  -c "$dir/c/ball_and_beam_controller.c" -o "$work/gen_c.o"
"$cxx" -std=c++17 "${flags[@]}" -I"$root/bench" -c "$root/bench/step_hand.cpp" -o "$work/hand.o"
# shellcheck disable=SC2086
"$cxx" -std=c++17 "${flags[@]}" $eigen -I"$root/bench" -I"$dir" -DCALLGRIND_STEP_PREPARED \
  -c "$root/bench/callgrind_step.cpp" -o "$work/main.o"
"$cxx" "$work"/*.o -o "$work/callgrind_step" -lm

# Instructions executed inside one function (and what it calls: sin, cos,
# sqrt, asinh), over the whole run.
count() {
  local variant="$1" function="$2"
  valgrind --tool=callgrind --callgrind-out-file="$work/$variant.out" \
    --toggle-collect="$function" "$work/callgrind_step" "$variant" "$calls" >/dev/null 2>"$work/$variant.log"
  callgrind_annotate "$work/$variant.out" 2>/dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'
}

hand=$(count hand 'bench::step_hand*')
generated=$(count generated 'bench::step_generated_cse*')
generated_c=$(count generated_c 'bench::step_generated_c*')
prepared=$(count generated_prepared '*step_generated_prepared*')
echo "calls: $calls (64 fixed states, prm = the spec's defaults)"
awk -v h="$hand" -v g="$generated" -v c="$generated_c" -v p="$prepared" -v n="$calls" 'BEGIN {
  printf "hand-written    %8.1f instructions per call  1.000\n", h / n
  printf "generated C++   %8.1f instructions per call  %.3f\n", g / n, g / h
  printf "generated C99   %8.1f instructions per call  %.3f\n", c / n, c / h
  printf "generated C++, Params filled once (not the runtime convention)  %.1f  %.3f\n", p / n, p / h
  exit (g > h) ? 1 : 0
}'
