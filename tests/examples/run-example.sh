#!/bin/bash
# run-example.sh — run an example's main (build/ergo -f examples/NAME.scm -m ARGS...) in a scratch
# directory and compare its standard output with tests/examples/NAME[-ARG].out.
set -u
ergo=$1; name=$2; shift 2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
expected="$here/$name${1:+-$1}.out"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
"$ergo" -f "$root/examples/$name.scm" -m "$@" >actual 2>stderr
status=$?
if [ $status -ne 0 ]; then
  echo "exit status $status"; cat stderr; exit 1
fi
if ! diff -u "$expected" actual; then exit 1; fi
echo "ok"
