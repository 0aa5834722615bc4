#!/bin/bash
# squirrel-tournament.sh SOURCE-DIR ERGO SERVER — projects/squirrels/tournament: two short games
# of the forager against the systematic squirrel, seats swapped, and its table of results.
SRC=$(realpath "$1") ERGO=$(realpath "$2") SERVER=$(realpath "$3")
. "$(dirname "$0")/lib.sh"
"$SRC/projects/squirrels/tournament" --games 2 --seed 87 --time-limit 2500 --ergo "$ERGO" --server "$SERVER" \
  forager systematic >"$TMP/out" 2>"$TMP/err"
status=$?
cat "$TMP/out"
check "the tournament runs: status 0" [ "$status" = 0 ]
check "one line per game, the seats swapped" \
  bash -c "grep -qE '^game 1: seed 87, Nutty forager, Skwirl systematic: (won|time|empty) at time [0-9]+, won by ' '$TMP/out' &&
           grep -qE '^game 2: seed 88, Nutty systematic, Skwirl forager: (won|time|empty) at time [0-9]+, won by ' '$TMP/out'"
check "the table's heading" grep -qE '^squirrel +games +wins +eaten +acorns +out +actions$' "$TMP/out"
check "a row for each squirrel, with its two games" \
  bash -c "grep -qE '^forager +2 +[0-9]+ ' '$TMP/out' && grep -qE '^systematic +2 +[0-9]+ ' '$TMP/out'"
check "both squirrels acted" bash -c "[ \$(awk '\$1 == \"forager\" || \$1 == \"systematic\" { if (\$7 > 10) n++ } END { print n }' '$TMP/out') = 2 ]"
check "no complaints" [ ! -s "$TMP/err" ]
"$SRC/projects/squirrels/tournament" --ergo "$ERGO" --server "$SERVER" nobody systematic >"$TMP/out" 2>"$TMP/err"
status=$?
check "an unknown squirrel: a failing status" [ "$status" != 0 ]
check "... and a message naming it" grep -q "no squirrel program 'nobody'" "$TMP/err"
finish
