#!/bin/bash
# run-example-tests.sh — run every program in examples/ and compare its output
# with tests/examples/NAME.out.
#
#   tests/examples/run-example-tests.sh path/to/ergo
#
# The command line of an example is its first ";;; Run:" comment (paths
# relative to the project root; two spaces end it). Each runs in a scratch
# directory (plans may write tmp.dot); its standard output is compared, with
# elapsed times ("after 12 ms") masked.
set -u
ergo=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch" || exit 1
failures=0 count=0
mask() { sed -E 's/[0-9]+ ms/N ms/g'; }
for expected in "$here"/*.out; do
  name=$(basename "$expected" .out)
  file=$root/examples/$name.scm
  count=$((count + 1))
  run=$(sed -n 's/^;;; Run: build\/ergo \(.*\)$/\1/p' "$file" | head -1 | sed 's/  .*//; s#examples/#'"$root"'/examples/#g')
  if [ -z "$run" ]; then
    echo "FAIL $name: no ';;; Run:' line in $file"; failures=$((failures + 1)); continue
  fi
  # shellcheck disable=SC2086
  actual=$(timeout 120 "$ergo" $run 2>/dev/null </dev/null | mask)
  if [ "$actual" == "$(mask <"$expected")" ]; then
    echo "ok   $name"
  else
    echo "FAIL $name"
    diff <(mask <"$expected") <(echo "$actual") | head -10
    failures=$((failures + 1))
  fi
done
# examples/README.md indexes every example with the command of its ";;; Run:" line.
index=$root/examples/README.md
for file in "$root"/examples/*.scm; do
  name=$(basename "$file")
  run=$(sed -n 's/^;;; Run: build\/\(ergo .*\)$/\1/p' "$file" | head -1 | sed 's/  .*//')
  [ -n "$run" ] || run="ergo -f examples/$name"
  if ! grep -qF -- "| \`$name\` |" "$index"; then
    echo "FAIL index: $name is not in examples/README.md"; failures=$((failures + 1))
  elif ! grep -F -- "| \`$name\` |" "$index" | grep -qF -- "\`$run"; then
    echo "FAIL index: the command of $name in examples/README.md is not \`$run\`"; failures=$((failures + 1))
  fi
done
for listed in $(sed -n 's/^| `\([^`]*\.scm\)` |.*/\1/p' "$index"); do
  [ -e "$root/examples/$listed" ] || { echo "FAIL index: examples/README.md lists $listed, which is not there"; failures=$((failures + 1)); }
done
echo "$((count - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
