#!/usr/bin/env bash
# Installs every Debian package that idapbc's build, tests, benchmarks and
# plots need. Idempotent; run as root (CI does). Debian 12 (bookworm) names.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libginac-dev libcln-dev          # symbolic core
  libeigen3-dev                    # generated code, runtime linear algebra
  libfmt-dev                       # formatting, shortest round-trip doubles
  libtomlplusplus-dev              # spec parsing with source regions
  libcli11-dev                     # command line
  libkainjow-mustache-dev          # templates/ rendering
  libboost-dev                     # Boost.Odeint (header-only)
  catch2                           # tests (v2)
  libbenchmark-dev                 # bench/
  libdtl-dev                       # unified diffs for `idapbc diff`
  nlohmann-json3-dev               # --json reports, run summaries
  libsundials-dev                  # CVODE BDF, `simulate --integrator cvode` (runtime/cvode_stepper.cpp)
  gnuplot-nox                      # PNG figures
  libtbb-dev                       # `idapbc sweep`: runs on every core (oneTBB)
  libopenmpi-dev openmpi-bin       # `mpirun -n N idapbc sweep`, and its test in CI
  gcc-arm-none-eabi libnewlib-arm-none-eabi  # the Cortex-M4F build check (scripts/cortex-m.sh)
  valgrind                         # instruction counts of the step (bench/callgrind_step.sh)
  help2man                         # the idapbc.1 man page, from --help
  dpkg-dev file                    # cpack -G DEB (dpkg-shlibdeps)
  clang libclang-rt-14-dev         # the sanitizer build and libFuzzer (scripts/sanitize.sh, fuzz.sh)
  llvm                             # llvm-symbolizer: function names and file:line in sanitizer reports
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing ${missing[*]}; run as root" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
