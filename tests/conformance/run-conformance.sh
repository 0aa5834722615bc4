#!/bin/bash
# run-conformance.sh — run the book's conformance corpus (../shared/conformance)
# with the given ergo binary. Every case named in must-pass.txt must pass; the
# others are reported but do not fail the test. Without the corpus, fail.
set -u
ergo=$1
here=$(cd "$(dirname "$0")" && pwd)
corpus=${ERGO_CONFORMANCE:-$here/../../../shared/conformance}
if [ ! -x "$corpus/run.sh" ]; then
  echo "conformance corpus not found at $corpus (set ERGO_CONFORMANCE)"
  exit 1
fi
# The cases run in cases/, where the plan-drawing ones write tmp.dot and
# read it back: a private copy of the corpus (2 MB) keeps runs that happen
# at the same time (this test and another checkout's) from clobbering it.
copy=$(mktemp -d)
trap 'rm -rf "$copy"' EXIT
cp -r "$corpus/." "$copy/"
out=$(SKIP_SLOW=${SKIP_SLOW:-1} CASE_TIMEOUT=${CASE_TIMEOUT:-30} "$copy/run.sh" "$ergo" 2>&1)
echo "$out" | tail -1
status=0
while read -r name; do
  case "$name" in ''|\#*) continue ;; esac
  if echo "$out" | grep -q "^FAIL $name:"; then
    echo "$out" | grep "^FAIL $name:"
    status=1
  fi
done < "$here/must-pass.txt"
exit $status
