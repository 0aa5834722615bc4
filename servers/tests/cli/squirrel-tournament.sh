#!/bin/bash
# squirrel-tournament.sh SOURCE-DIR ERGO SERVER — projects/squirrels/tournament: two games of the
# forager against the systematic squirrel, seats swapped, on the actions clock (so that no
# outcome depends on how busy the machine is), and its table of results: the forager wins.
SRC=$(realpath "$1") ERGO=$(realpath "$2") SERVER=$(realpath "$3")
. "$(dirname "$0")/lib.sh"
# Seed 87: the forager, from Nutty's corner, wins at time 7772 (as it does alone, see
# squirrel-world-ergo.sh); seed 88, from Skwirl's: both squirrels starve before 9000.
"$SRC/projects/squirrels/tournament" --games 2 --seed 87 --clock actions --time-limit 9000 --game-timeout 80 \
  --ergo "$ERGO" --server "$SERVER" forager systematic >"$TMP/out" 2>"$TMP/err"
status=$?
cat "$TMP/out" "$TMP/err"
check "the tournament runs: status 0" [ "$status" = 0 ]
check "one line per game, the seats swapped; the forager wins the first" \
  bash -c "grep -qE '^game 1: seed 87, Nutty forager, Skwirl systematic: won at time [0-9]+, won by forager \(Nutty\)$' '$TMP/out' &&
           grep -qE '^game 2: seed 88, Nutty systematic, Skwirl forager: (won|time|empty) at time [0-9]+, won by ' '$TMP/out'"
check "the table's heading" grep -qE '^squirrel +games +wins +eaten +acorns +out +actions$' "$TMP/out"
check "a row for each squirrel, with its two games" \
  bash -c "grep -qE '^forager +2 +[0-9]+ ' '$TMP/out' && grep -qE '^systematic +2 +[0-9]+ ' '$TMP/out'"
wins() { awk -v who="$1" '$1 == who { print $3 }' "$TMP/out"; }
check "the forager beats the systematic squirrel ($(wins forager) wins to $(wins systematic)), which comes first" \
  bash -c "[ '$(wins forager)' -gt '$(wins systematic)' ] && sed -n '/^squirrel /{n;p}' '$TMP/out' | grep -q '^forager '"
check "both squirrels acted" bash -c "[ \$(awk '\$1 == \"forager\" || \$1 == \"systematic\" { if (\$7 > 10) n++ } END { print n }' '$TMP/out') = 2 ]"
check "no complaints" [ ! -s "$TMP/err" ]
"$SRC/projects/squirrels/tournament" --ergo "$ERGO" --server "$SERVER" nobody systematic >"$TMP/out" 2>"$TMP/err"
status=$?
check "an unknown squirrel: a failing status" [ "$status" != 0 ]
check "... and a message naming it" grep -q "no squirrel program 'nobody'" "$TMP/err"
"$SRC/projects/squirrels/tournament" --games 1 --ergo "$ERGO" --server /bin/false forager systematic >"$TMP/out" 2>"$TMP/err"
status=$?
check "a game without a result: a failing status" [ "$status" != 0 ]
check "... and a message" grep -q "game 1 (seed 1): no result" "$TMP/err"
finish
