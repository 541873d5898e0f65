#!/usr/bin/env bash
# Runs every command of a Markdown document, so the document cannot go stale.
#
#   run_doc_commands.sh DOC.md IDAPBC_BINARY SOURCE_DIR
#
# In ```console blocks, a line "$ command" is run with bash in a scratch copy
# of the repository's systems/ folder, with `idapbc` on PATH. A trailing
# "# exit N" says the exit code the command must return (default 0). The lines
# after a command, up to the next command or the end of the block, are output
# the command must print: each non-blank line (other than "...") must appear,
# whitespace-trimmed, in its stdout or stderr.
set -uo pipefail
doc=$1 idapbc=$2 source_dir=$3

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$source_dir/systems" "$work/systems"
mkdir "$work/bin"
ln -s "$idapbc" "$work/bin/idapbc"
export PATH="$work/bin:$PATH"
export XDG_CACHE_HOME="$work/cache"

failures=0 commands=0
in_block=0 command="" expected_rc=0 expected=() line_no=0 command_line=0

run_pending() {
  [ -z "$command" ] && return
  commands=$((commands + 1))
  local output rc
  output=$(cd "$work" && bash -c "$command" 2>&1)
  rc=$?
  local ok=1
  if [ "$rc" -ne "$expected_rc" ]; then
    echo "$doc:$command_line: '$command' exited $rc, the document says $expected_rc"
    ok=0
  fi
  local want
  for want in "${expected[@]}"; do
    if [[ "$output" != *"$want"* ]]; then
      echo "$doc:$command_line: '$command' did not print: $want"
      ok=0
    fi
  done
  if [ "$ok" -eq 0 ]; then
    failures=$((failures + 1))
    echo "---- its output ----"
    echo "$output" | head -40
    echo "--------------------"
  fi
  command="" expected=()
}

while IFS= read -r line || [ -n "$line" ]; do
  line_no=$((line_no + 1))
  if [ "$in_block" -eq 0 ]; then
    [[ "$line" == '```console'* ]] && in_block=1
    continue
  fi
  if [[ "$line" == '```'* ]]; then
    run_pending
    in_block=0
    continue
  fi
  if [[ "$line" == '$ '* ]]; then
    run_pending
    command=${line#'$ '}
    command_line=$line_no
    expected_rc=0
    if [[ "$command" =~ ^(.*[^[:space:]])[[:space:]]+#\ exit\ ([0-9]+)[[:space:]]*$ ]]; then
      command=${BASH_REMATCH[1]}
      expected_rc=${BASH_REMATCH[2]}
    fi
    continue
  fi
  trimmed=$(echo "$line" | sed -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//')
  [ -n "$trimmed" ] && [ "$trimmed" != "..." ] && [ -n "$command" ] && expected+=("$trimmed")
done < "$doc"
run_pending

echo "$doc: $commands commands, $failures failed"
[ "$commands" -gt 0 ] && [ "$failures" -eq 0 ]
