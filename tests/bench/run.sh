#!/bin/bash
# run.sh — measure the benchmarks and print markdown tables for docs/benchmarks.md.
#
#   tests/bench/run.sh [ergo-binary] [shared-bench-dir] [rounds]
#
# In-process time: the best of the runs of (time (bench)) inside one process
# (the "real time" Racket's time prints). Whole process: the best elapsed
# time and the peak resident memory of separate processes, from /usr/bin/time.
# Racket and Guile are measured when installed. Rounds default to 3.
set -u
here=$(cd "$(dirname "$0")" && pwd)
ergo=${1:-$here/../../build/ergo}
shared=${2:-$here/../../../shared/bench}
rounds=${3:-3}
ergo=$(cd "$(dirname "$ergo")" && pwd)/$(basename "$ergo")

best_inproc() {   # best_inproc CMD... : best real time printed by (time ...)
  local best=""
  for _ in $(seq "$rounds"); do
    local t
    t=$("$@" 2>/dev/null | sed -n 's/.*real time: \([0-9]*\).*/\1/p' | tail -1)
    [ -z "$t" ] && { echo "-"; return; }
    if [ -z "$best" ] || [ "$t" -lt "$best" ]; then best=$t; fi
  done
  echo "$best"
}

best_process() {  # best_process CMD... : "seconds KB" of the fastest run
  local best="" mem=""
  for _ in $(seq "$rounds"); do
    local out
    out=$( { /usr/bin/time -f '%e %M' "$@" >/dev/null 2>/dev/null; } 2>&1 | tail -1)
    local t=${out% *} m=${out#* }
    [ -z "$t" ] && { echo "- -"; return; }
    if [ -z "$best" ] || awk "BEGIN{exit !($t < $best)}"; then best=$t; mem=$m; fi
  done
  echo "$best $mem"
}

echo "## ERGO benchmarks (../shared/bench)"
echo
echo "| program | (bench) in-process ms | whole process s | peak memory MB |"
echo "|---|---:|---:|---:|"
cd "$shared" || exit 1
for b in deterministic while-loop choose-first backtrack star count grocery lift sonar bayes; do
  [ -f "$b.scm" ] || continue
  ms=$(best_inproc "$ergo" -f "$b.scm" -e '(time (bench))')
  read -r secs kb <<<"$(best_process "$ergo" -f "$b.scm" -e '(bench)')"
  mb=$([ "$kb" = "-" ] && echo "-" || awk "BEGIN{printf \"%.0f\", $kb/1024}")
  echo "| $b | $ms | $secs | $mb |"
done
echo
echo "## Scheme benchmarks (tests/bench/scheme)"
echo
echo "| program | ergo s | racket s | guile s |"
echo "|---|---:|---:|---:|"
cd "$here/scheme" || exit 1
for b in fib tak nqueens deriv strings hashes; do
  read -r e _ <<<"$(best_process "$ergo" -f "$b.scm" -e '(bench)')"
  r="-"; g="-"
  if command -v racket >/dev/null; then read -r r _ <<<"$(best_process racket -f "$b.scm" -e '(bench)')"; fi
  if command -v guile >/dev/null; then
    guile -l guile-compat.scm -l "$b.scm" -c '(bench)' >/dev/null 2>&1  # compile once
    read -r g _ <<<"$(best_process guile -l guile-compat.scm -l "$b.scm" -c '(bench)')"
  fi
  echo "| $b | $e | $r | $g |"
done
