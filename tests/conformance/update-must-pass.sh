#!/bin/bash
# update-must-pass.sh — add every conformance case that now passes to must-pass.txt.
# Cases already listed stay listed (a regression must be fixed, not unlisted).
set -u
here=$(cd "$(dirname "$0")" && pwd)
ergo=${1:-$here/../../build/ergo}
corpus=${ERGO_CONFORMANCE:-$here/../../../shared/conformance}
out=$(VERBOSE=1 SKIP_SLOW=${SKIP_SLOW:-1} CASE_TIMEOUT=${CASE_TIMEOUT:-20} "$corpus/run.sh" "$ergo" 2>&1)
{
  grep '^#' "$here/must-pass.txt"
  { grep -v '^#' "$here/must-pass.txt"; echo "$out" | sed -n 's/^ok   \([^ ]*\) .*/\1/p'; } | grep -v '^$' | sort -u
} > "$here/must-pass.txt.new"
mv "$here/must-pass.txt.new" "$here/must-pass.txt"
echo "$out" | tail -1
