#!/bin/bash
# run.sh — measure every benchmark and print the markdown tables of docs/benchmarks.md.
#
#   tests/bench/run.sh [ergo-binary] [shared-bench-dir] [rounds]
#
# Every time is the cpu time that (time EXPR) prints inside the process (for
# Guile, the same figure from get-internal-run-time), the median over `rounds`
# separate processes (default 3); every memory figure is the peak resident
# size of the median run, from /usr/bin/time. CPU time rather than elapsed
# time keeps the figures meaningful on a shared, loaded machine. ergo runs
# with its native tier on (the default) and off (ERGO_JIT=0); racket and
# guile-3.0 run the same Scheme files in the same run. The online section
# opens loopback TCP ports.
set -u
here=$(cd "$(dirname "$0")" && pwd)
ergo=${1:-$here/../../build/ergo}
shared=${2:-$here/../../../shared/bench}
rounds=${3:-3}
ergo=$(cd "$(dirname "$ergo")" && pwd)/$(basename "$ergo")
shared=$(cd "$shared" && pwd)
book=$(cd "$shared/../conformance/book/Examples" 2>/dev/null && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# measure CMD... : "ms KB" — median in-process cpu ms over the rounds, and the
# peak memory of that run ("- -" if the command fails or prints no time).
measure() {
  local runs=()
  for _ in $(seq "$rounds"); do
    local tf out t kb
    tf=$(mktemp)
    out=$( (cd "$scratch" && /usr/bin/time -o "$tf" -f '%M' "$@" 2>/dev/null) ) || { rm -f "$tf"; echo "- -"; return; }
    t=$(sed -n 's/.*cpu time: \([0-9]*\).*/\1/p' <<<"$out" | tail -1)
    kb=$(tail -1 "$tf"); rm -f "$tf"
    [ -z "$t" ] && { echo "- -"; return; }
    runs+=("$t $kb")
  done
  printf '%s\n' "${runs[@]}" | sort -n | sed -n "$(( (rounds + 1) / 2 ))p"
}

echo "Run of $(date -u '+%Y-%m-%d %H:%M UTC') on $(nproc) cores; load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)."
echo

ratio() { awk -v a="$1" -v b="$2" 'BEGIN{ if (a == "-" || b == "-" || b + 0 == 0) print "-"; else printf "%.1fx", a / b }'; }
mb() { awk -v k="$1" 'BEGIN{ if (k == "-") print "-"; else printf "%.0f", k / 1024 }'; }


# --- ERGO programs -----------------------------------------------------------
# The original ERGO on Racket CS, in-process ms on this machine kind, as given
# with the targets; its peak memory is known for choose-first (396 MB) and is
# at least that of Racket CS alone, 137 MB, for every other row.
declare -A reference=([pousse]=1950 [backtrack]=541 [star]=334 [while-loop]=893
  [deterministic]=572 [count]=199 [choose-first]=1295 [12bars]=760
  [grocery]=121 [lift]=121 [sonar]=2280 [bayes]=300 [jealous]=124 [striped]=92300)
declare -A reference_mb=([choose-first]=396)

ergo_row() {  # ergo_row KEY LABEL DIR FILE EXPR
  local key=$1 label=$2 dir=$3 file=$4 expr=$5
  local ref=${reference[$key]:--} refmb=${reference_mb[$key]:-137}
  read -r ms kb <<<"$(measure "$ergo" -f "$dir/$file" -e "(time $expr)")"
  read -r ms0 _ <<<"$(measure env ERGO_JIT=0 "$ergo" -f "$dir/$file" -e "(time $expr)")"
  local up aim memaim
  up=$(ratio "$ref" "$ms")
  aim=$(awk -v u="${up%x}" 'BEGIN{ if (u == "-") print "-"; else print (u >= 5 ? "yes" : "no") }')
  memaim=$(awk -v k="$kb" -v r="$refmb" 'BEGIN{ if (k == "-") print "-"; else print (k / 1024 <= r / 2 ? "yes" : "no") }')
  echo "| $label | $ref | $ms | $ms0 | $up | $aim | $(mb "$kb") | $memaim |"
}

echo "## ERGO programs"
echo
echo "In-process cpu ms, median of $rounds; \"original\" is the original ERGO on Racket CS."
echo "Peak memory is the whole process; the original's is at least 137 MB (Racket CS alone), 396 MB for choose-first."
echo
echo "| program | original ms | ours ms | ours, ERGO_JIT=0 | speed-up | 5x? | peak MB | at most half? |"
echo "|---|---:|---:|---:|---:|---|---:|---|"
for b in deterministic while-loop choose-first backtrack star count grocery lift sonar bayes; do
  [ -f "$shared/$b.scm" ] && ergo_row "$b" "$b" "$shared" "$b.scm" "(bench)"
done
if [ -n "$book" ]; then
  ergo_row jealous "jealous husbands (main)" "$book/PlanningExamples" jealous-main.scm "(main)"
  ergo_row striped "striped tower, ergo-genplan" "$book/PlanningExamples" striped.scm "(void (main))"
  ergo_row 12bars "12 bars, ergo-gendo" "$book/PlanningExamples" prog-12bars.scm "(void (main))"
  ergo_row pousse "pousse, first move at depth 6" "$book/GameExamples" pousse-main.scm \
    "((ergo-generate-move winner all-moves #t #:static static #:depth 6 #:infinity 512))"
fi

# --- classic Scheme programs ---------------------------------------------------
echo
echo "## Classic Scheme programs (tests/bench/classic)"
echo
echo "In-process cpu ms, median of $rounds, the same files in the same run."
echo
echo "| program | ours ms | ours, ERGO_JIT=0 | Guile 3 | Racket CS | ours / Guile | within 1.5x of Guile? | faster than Guile? |"
echo "|---|---:|---:|---:|---:|---:|---|---|"
cd "$here/classic" || exit 1
for b in fib tak ack nqueens mazefun primes deriv; do
  read -r e _ <<<"$(measure "$ergo" -f "$here/classic/$b.scm" -e '(time (bench))')"
  read -r e0 _ <<<"$(measure env ERGO_JIT=0 "$ergo" -f "$here/classic/$b.scm" -e '(time (bench))')"
  g="-"; r="-"
  if command -v guile-3.0 >/dev/null; then
    guile-3.0 -l guile-prelude.scm -l "$b.scm" -c '(bench)' >/dev/null 2>&1  # compile once
    read -r g _ <<<"$(measure guile-3.0 -l "$here/classic/guile-prelude.scm" -l "$here/classic/$b.scm" -c '(time (bench))')"
  fi
  if command -v racket >/dev/null; then
    read -r r _ <<<"$(measure racket -f "$here/classic/$b.scm" -e '(time (bench))')"
  fi
  q=$(ratio "$e" "$g")
  # judged on the times themselves, not on the rounded ratio
  within=$(awk -v e="$e" -v g="$g" 'BEGIN{ if (e == "-" || g == "-") print "-"; else print (e <= 1.5 * g ? "yes" : "no") }')
  faster=$(awk -v e="$e" -v g="$g" 'BEGIN{ if (e == "-" || g == "-") print "-"; else print (e < g ? "yes" : "no") }')
  echo "| $b | $e | $e0 | $g | $r | $q | $within | $faster |"
done

# --- start-up -------------------------------------------------------------------
echo
# elapsed and cpu (user + system) ms of each of 21 processes, to the millisecond
startup=$(TIMEFORMAT='%3R %3U %3S'; for _ in $(seq 21); do
  { time "$ergo" -e '(void)' >/dev/null 2>&1; } 2>&1 | tail -1; done)
el=$(awk '{ printf "%.0f\n", $1 * 1000 }' <<<"$startup" | sort -n)
cpu=$(awk '{ printf "%.0f\n", ($2 + $3) * 1000 }' <<<"$startup" | sort -n)
echo "Start-up, an empty program (\`ergo -e '(void)'\`, 21 processes): elapsed best $(head -1 <<<"$el") ms," \
  "median $(sed -n 11p <<<"$el") ms; cpu (user + system) best $(head -1 <<<"$cpu") ms, median $(sed -n 11p <<<"$cpu") ms."

# --- online ----------------------------------------------------------------------
echo
echo "## Online reaction time (tests/bench/online)"
echo
"$here/online/run.sh" "$ergo"
echo
echo "Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)."
