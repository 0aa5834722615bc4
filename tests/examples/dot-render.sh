#!/bin/bash
# dot-render.sh — ergo-genplan writes tmp.dot and, with Graphviz installed, tmp.svg
# (or the format #:draw? names); without dot on PATH only tmp.dot, silently unless a format was named.
set -u
ergo=$1
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
command -v dot >/dev/null || fail "Graphviz's dot is not installed (tests/setup.sh installs graphviz)"
plan() { "$ergo" -f "$here/dot-plan.scm" -e "(ergo-genplan towers? (list (pick! 'A) (put! 'B) (put! 'C)) $1)"; }

plan "" >out 2>err || { cat out err; fail "ergo-genplan"; }
[ -s tmp.dot ] || { cat err; fail "tmp.dot was not written"; }
grep -q '^digraph{' tmp.dot || { cat tmp.dot; fail "tmp.dot is not a digraph"; }
[ -s tmp.svg ] || { cat err; fail "tmp.svg was not written"; }
grep -q '<svg' tmp.svg || fail "tmp.svg is not SVG"
grep -q 'STOP' tmp.svg || fail "the final state is not drawn"
grep -q '(pick! A)' tmp.svg || fail "the action of the start state is not drawn"
grep -qx 'Writing plan in file tmp.svg' err || { cat err; fail "no message about tmp.svg"; }
echo "ok: #:draw? writes tmp.dot and tmp.svg"

rm -f tmp.*
plan "#:draw? 'png" >out 2>err || { cat out err; fail "ergo-genplan #:draw? 'png"; }
[ "$(head -c 4 tmp.png | tail -c 3)" = PNG ] || { cat err; fail "tmp.png is not a PNG picture"; }
[ ! -e tmp.svg ] || fail "tmp.svg written when 'png was asked"
echo "ok: #:draw? 'png writes tmp.png"

rm -f tmp.*
plan "#:draw? #f" >out 2>err || { cat out err; fail "ergo-genplan #:draw? #f"; }
[ ! -e tmp.dot ] && [ ! -e tmp.svg ] || fail "#:draw? #f drew the plan"
echo "ok: #:draw? #f draws nothing"

rm -f tmp.*
PATH=/nonexistent plan "" >out 2>err || { cat out err; fail "ergo-genplan without dot"; }
[ -s tmp.dot ] && [ ! -e tmp.svg ] || fail "without dot: tmp.dot only expected"
grep -q 'Graphviz' err && { cat err; fail "a message about Graphviz when no format was asked for"; }
PATH=/nonexistent plan "#:draw? 'svg" >out 2>err || { cat out err; fail "ergo-genplan 'svg without dot"; }
grep -q '^Graphviz is not installed' err || { cat err; fail "no message when 'svg was asked for without dot"; }
echo "ok: without dot, tmp.dot only"

# the knowledge-based planner draws the same way
rm -f tmp.*
"$ergo" -f "$here/dot-plan.scm" -e "(ergo-gendo (:act (pick! 'A)) #:draw? 'svg)" >out 2>err || { cat out err; fail "ergo-gendo"; }
[ -s tmp.svg ] || { cat err; fail "ergo-gendo did not write tmp.svg"; }
echo "ok: ergo-gendo writes tmp.svg"
