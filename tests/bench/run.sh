#!/bin/bash
# run.sh — measure the benchmarks and print markdown tables for docs/benchmarks.md.
#
#   tests/bench/run.sh [ergo-binary] [shared-bench-dir] [rounds]
#
# In-process time: the best, over the rounds, of the cpu time that
# (time (bench)) prints inside one process. Whole process: the best user+system
# time and the peak resident memory of separate processes, from /usr/bin/time.
# CPU time rather than elapsed time keeps the figures meaningful on a shared,
# loaded machine. Racket and Guile are measured when installed. Rounds default to 3.
set -u
here=$(cd "$(dirname "$0")" && pwd)
ergo=${1:-$here/../../build/ergo}
shared=${2:-$here/../../../shared/bench}
rounds=${3:-3}
ergo=$(cd "$(dirname "$ergo")" && pwd)/$(basename "$ergo")
book=$(cd "$shared/../conformance/book" 2>/dev/null && pwd)

best_inproc() {   # best_inproc CMD... : best cpu time printed by (time ...)
  local best=""
  for _ in $(seq "$rounds"); do
    local t
    t=$("$@" 2>/dev/null | sed -n 's/.*cpu time: \([0-9]*\).*/\1/p' | tail -1)
    [ -z "$t" ] && { echo "-"; return; }
    if [ -z "$best" ] || [ "$t" -lt "$best" ]; then best=$t; fi
  done
  echo "$best"
}

best_process() {  # best_process CMD... : "seconds KB" of the run with least cpu time
  local best="" mem=""
  for _ in $(seq "$rounds"); do
    local out
    local tf
    tf=$(mktemp)
    if ! /usr/bin/time -o "$tf" -f '%U %S %M' "$@" >/dev/null 2>/dev/null; then
      rm -f "$tf"; echo "- -"; return
    fi
    out=$(tail -1 "$tf"); rm -f "$tf"
    read -r u s m <<<"$out"
    [ -z "${m:-}" ] && { echo "- -"; return; }
    local t
    t=$(awk "BEGIN{printf \"%.2f\", $u + $s}")
    if [ -z "$best" ] || awk "BEGIN{exit !($t < $best)}"; then best=$t; mem=$m; fi
  done
  echo "$best $mem"
}

# The original ERGO on Racket CS, in-process ms, as given with the targets.
declare -A reference=([deterministic]=544 [while-loop]=913 [choose-first]=1711
  [backtrack]=578 [star]=377 [count]=232 [grocery]=121 [lift]=121
  [sonar]=2280 [bayes]=300 ["jealous husbands (main)"]=124)

row() {  # row NAME DIR FILE EXPR : one table row
  local name=$1 dir=$2 file=$3 expr=$4
  local ref=${reference[$name]:-}
  ( cd "$dir" || exit 1
    ms=$(best_inproc "$ergo" -f "$file" -e "(time $expr)")
    read -r secs kb <<<"$(best_process "$ergo" -f "$file" -e "$expr")"
    mb=$([ "$kb" = "-" ] && echo "-" || awk "BEGIN{printf \"%.0f\", $kb/1024}")
    ratio="-"
    if [ -n "$ref" ] && [ "$ms" != "-" ]; then
      ratio=$(awk "BEGIN{printf \"%.1fx\", $ref / ($ms > 0 ? $ms : 1)}")
    fi
    echo "| $name | ${ref:--} | $ms | $ratio | $secs | $mb |" )
}

echo "## ERGO benchmarks"
echo
echo "| program | Racket ERGO ms | in-process cpu ms | speed-up | whole process cpu s | peak memory MB |"
echo "|---|---:|---:|---:|---:|---:|"
for b in deterministic while-loop choose-first backtrack star count grocery lift sonar bayes; do
  [ -f "$shared/$b.scm" ] && row "$b" "$shared" "$b.scm" "(bench)"
done
if [ -n "$book" ]; then
  row "jealous husbands (main)" "$book/Examples/PlanningExamples" jealous-main.scm "(main)"
  row "fox, hen, grain (main)" "$book/Examples/PlanningExamples" farmer.scm "(main)"
fi
echo
echo "Loading the 10^6 states of sonar.scm and bayes.scm (define-states; whole process cpu s, peak memory MB;"
echo "Racket ERGO: sonar 0.87 s, bayes 1.48 s):"
echo
echo "| program | load cpu s | peak memory MB |"
echo "|---|---:|---:|"
for b in sonar bayes; do
  [ -f "$shared/$b.scm" ] || continue
  read -r secs kb <<<"$(cd "$shared" && best_process "$ergo" -f "$b.scm")"
  mb=$([ "$kb" = "-" ] && echo "-" || awk "BEGIN{printf \"%.0f\", $kb/1024}")
  echo "| $b | $secs | $mb |"
done
echo
startup=$(for _ in $(seq 20); do
  /usr/bin/time -f '%e' "$ergo" -e '(void)' 2>&1 >/dev/null | tail -1; done | sort -n | head -1)
echo "Start-up, an empty program (best elapsed of 20 processes): $startup s"

echo
echo "## Scheme benchmarks (tests/bench/scheme), whole process cpu s"
echo
echo "| program | ergo | racket | guile |"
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
