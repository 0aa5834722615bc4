#!/bin/bash
# differential.sh — every Scheme test file run with the native tier off (ERGO_JIT=0)
# and with every procedure compiled at its first call (ERGO_JIT_THRESHOLD=1): the
# two outputs (standard output and standard error) must be identical, but for
# durations ("Plan found after 3 ms.") and AddressSanitizer's warnings.
# Usage: tests/jit/differential.sh build/ergo
set -u
ergo=$1
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/../scheme" || exit 1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
status=0
n=0
for t in test-*.scm; do
  ERGO_JIT=0 timeout 300 "$ergo" -f harness.scm -f "$t" -e '(test-summary)' >"$scratch/off" 2>&1
  off_rc=$?
  ERGO_JIT_THRESHOLD=1 timeout 300 "$ergo" -f harness.scm -f "$t" -e '(test-summary)' >"$scratch/on" 2>&1
  on_rc=$?
  n=$((n + 1))
  # (and but for AddressSanitizer's warnings, which carry a process id)
  sed -i -E -e 's/[0-9]+ ms/N ms/g' -e '/^==[0-9]+==WARNING: ASan /d' "$scratch/off" "$scratch/on"
  if ! cmp -s "$scratch/off" "$scratch/on" || [ "$off_rc" != "$on_rc" ]; then
    echo "DIFFERENT: $t (status $off_rc off, $on_rc compiled)"
    diff "$scratch/off" "$scratch/on" | head -20
    status=1
  fi
done
echo "$n Scheme test files compared"
exit $status
