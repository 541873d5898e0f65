#!/usr/bin/env bash
# Builds every shipped system's C99 controller for a Cortex-M4F, the kind of
# microcontroller IDA-PBC controllers ship on, in double and in float
# (`--precision float`, also with -Wdouble-promotion), all with -Werror, and
# prints the object sizes as a Markdown table (docs/codegen.md). Needs
# Debian's gcc-arm-none-eabi and libnewlib-arm-none-eabi
# (scripts/install-deps.sh installs them). Usage:
#   scripts/cortex-m.sh [path/to/idapbc]
set -euo pipefail
cd "$(dirname "$0")/.."
idapbc=${1:-build/idapbc}
flags=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2
       -std=c99 -Wall -Wextra -Werror -pedantic)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| system | precision | .text [bytes] | .data [bytes] | .bss [bytes] |"
echo "|---|---|---|---|---|"
for spec in systems/*.toml; do
  system=$(basename "$spec" .toml)
  for precision in double float; do
    out=$work/$system-$precision
    "$idapbc" generate "$spec" -o "$out" --target c --precision "$precision" > /dev/null
    extra=()
    [ "$precision" = float ] && extra=(-Wdouble-promotion -Wfloat-conversion)
    arm-none-eabi-gcc "${flags[@]}" "${extra[@]}" -c "$out/${system}_controller.c" -o "$out.o"
    read -r text data bss _ < <(arm-none-eabi-size "$out.o" | tail -1)
    echo "| $system | $precision | $text | $data | $bss |"
  done
done
