#!/bin/bash
# dot-render.sh — ergo-genplan writes tmp.dot; where Graphviz is installed, dot renders it to SVG.
# Exits 77 (reported as skipped) when the dot utility is not installed.
set -u
ergo=$1
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
"$ergo" -f "$here/dot-plan.scm" -e '(plan)' >out 2>err || { cat out err; exit 1; }
if [ ! -s tmp.dot ]; then echo "tmp.dot was not written"; cat err; exit 1; fi
grep -q '^digraph{' tmp.dot || { echo "tmp.dot is not a digraph"; cat tmp.dot; exit 1; }
if ! command -v dot >/dev/null 2>&1; then
  echo "dot is not installed: the rendering of tmp.dot to SVG is skipped"
  exit 77
fi
dot -Tsvg tmp.dot -o plan.svg || { echo "dot failed"; cat tmp.dot; exit 1; }
grep -q '<svg' plan.svg || { echo "no SVG produced"; exit 1; }
grep -q 'STOP' plan.svg || { echo "the final state is not drawn"; exit 1; }
grep -q '(pick! A)' plan.svg || { echo "the action of the start state is not drawn"; exit 1; }
echo "ok: plan.svg rendered"
