#!/bin/bash
# compare.sh — how long the book's driver and evasive-car.scm survive the scripted chaser, seed by seed.
#
#   projects/carchase/compare.sh [SEEDS] [SPEED] [TIME-LIMIT]
#
# Plays one game per driver per seed (1..SEEDS, default 10) on the headless
# game with the scripted chaser, SPEED times real time (default 2), each at
# most TIME-LIMIT game seconds (default 120), and prints a Markdown table of
# the survival times and their means. The games run one after another on
# port 8123. The same seed gives the same terrain and starts; the times also
# depend on when ERGO's actions arrive, so two runs differ a little.
set -u
here=$(cd "$(dirname "$0")" && pwd)
seeds=${1:-10} speed=${2:-2} limit=${3:-120}
survival() {  # survival DRIVER SEED: the seconds from the game's result line
  "$here/play.sh" --driver "$1" --view lines --patrol chaser --quiet --seed "$2" \
    --speed "$speed" --time-limit "$limit" 2>/dev/null </dev/null |
    sed -n 's/^JoyRide survived \([0-9.]*\) s.*/\1/p'
}
echo "| seed | book (u3d-car.scm) | evasive-car.scm |"
echo "|---:|---:|---:|"
book_total=0 ours_total=0 wins=0
for seed in $(seq "$seeds"); do
  b=$(survival book "$seed") o=$(survival evasive "$seed")
  echo "| $seed | ${b:-?} | ${o:-?} |"
  book_total=$(awk -v a="$book_total" -v b="${b:-0}" 'BEGIN { print a + b }')
  ours_total=$(awk -v a="$ours_total" -v b="${o:-0}" 'BEGIN { print a + b }')
  wins=$(awk -v w="$wins" -v b="${b:-0}" -v o="${o:-0}" 'BEGIN { print w + (o > b) }')
done
awk -v b="$book_total" -v o="$ours_total" -v n="$seeds" -v w="$wins" 'BEGIN {
  printf "| mean | %.1f | %.1f |\n\nevasive-car.scm survived longer on %d of %d seeds.\n", b / n, o / n, w, n }'
