#!/bin/bash
# squirrel-world-ergo.sh ERGO SERVER SOURCE-DIR — the book's squirrels (projects/squirrels) run
# by ergo against the Squirrel World over loopback: the systematic forager alone gathers and
# eats acorns and the game ends with a result line; then four squirrels play at once, their
# ports given on the command line and in the environment.
ERGO=$(realpath "$1") SERVER=$(realpath "$2") SRC=$(realpath "$3")
. "$(dirname "$0")/lib.sh"
SQ="$SRC/projects/squirrels"
# wait_game PID: waits (at most 40 s) for a server to end its game; sets STATUS.
wait_game() {
  if wait_until 40 gone "$1"; then wait "$1"; STATUS=$?; else STATUS=timeout; fi
}

# Seed 87 has acorns at (0,28) and (0,24), on Nutty's way north. The actions clock makes the
# game the same however busy the machine is: with a pace of 32 ticks after each answer (what
# ergo's 0.1 s rest after each action costs at speed 4), Nutty is below 25% when it feels at
# the end of its first column, and eats one of the acorns it carries, at time 2731.
start_server one "$SERVER" 0 --seed 87 --clock actions --idle 60 --pace 32 --time-limit 3300 --view none || exit 1
(cd "$TMP" && timeout 60 "$ERGO" -f "$SQ/systematic-main.scm" -m "$PORT" >"$TMP/sys.out" 2>"$TMP/sys.err")
status=$?
check "the systematic squirrel ends when the game does: status 0" [ "$status" = 0 ]
check "... saying why" grep -q "The Squirrel World closed the connection: Nutty is out of the game." "$TMP/sys.err"
wait_game "$PID"
check "the server ends with the game: status 0" [ "$STATUS" = 0 ]
check "the squirrel picks the acorns on its way" \
  bash -c "grep -q 'Nutty picks an acorn at (0 28) at time 69' '$TMP/one.log' &&
           grep -q 'Nutty picks an acorn at (0 24) at time 644' '$TMP/one.log'"
check "... and eats one when hungry" grep -q 'Nutty eats an acorn at time 2731' "$TMP/one.log"
check "its status reports are on its standard output, with the hunger it felt" \
  diff - "$TMP/sys.out" <<<$'*** Low energy! Energy=10 Carrying=2 Stashed=0\nEnergy=96 Carrying=1 Stashed=0'
r=$(grep '^(squirrel-world ' "$TMP/one.out")
echo "result: $r"
check "the result line: the time limit, Nutty still playing with one acorn, one eaten" \
  grep -qF '(squirrel-world (seed 87) (time 3300) (end time) (winner #f) (squirrels (Nutty playing (acorns 1) (eaten 1) (energy 2400) (actions 90)) (Skwirl absent' <<<"$r"

# Four at once: the clock starts when all four have connected. The real clock, at speed 4.
start_server four "$SERVER" 0 --seed 87 --speed 4 --players 4 --time-limit 1500 --view none || exit 1
pids=()
(cd "$TMP" && exec timeout 60 "$ERGO" -f "$SQ/systematic-main.scm" -m "$PORT" >"$TMP/p1.out" 2>"$TMP/p1.err") &
pids+=($!); wait_log four 'client 1 plays Nutty'
(cd "$TMP" && SW_PORT=$PORT exec timeout 60 "$ERGO" -f "$SQ/simple-main.scm" -m >"$TMP/p2.out" 2>"$TMP/p2.err") &
pids+=($!); wait_log four 'client 2 plays Skwirl'
(cd "$TMP" && exec timeout 60 "$ERGO" -f "$SQ/random-main.scm" -m "$PORT" >"$TMP/p3.out" 2>"$TMP/p3.err") &
pids+=($!); wait_log four 'client 3 plays Edgy'
(cd "$TMP" && SW_PORT=$PORT exec timeout 60 "$ERGO" -f "$SQ/systematic-main.scm" -m >"$TMP/p4.out" 2>"$TMP/p4.err") &
pids+=($!)
PIDS+=("${pids[@]}")
wait_game "$PID"
check "four squirrels play a game to its end: status 0" [ "$STATUS" = 0 ]
for i in 0 1 2 3; do
  wait "${pids[$i]}"; st=$?
  check "squirrel program $((i + 1)) ends with the game: status 0" [ "$st" = 0 ]
done
r=$(grep '^(squirrel-world ' "$TMP/four.out")
echo "result: $r"
check "all four were in play to the end, each having acted" \
  grep -qE '\(end time\) \(winner #f\) \(squirrels \(Nutty playing .*\(actions [1-9][0-9]+\)\) \(Skwirl playing .*\(actions [1-9][0-9]+\)\) \(Edgy playing .*\(actions [1-9][0-9]+\)\) \(Wally playing .*\(actions [1-9][0-9]+\)\)\)\)$' <<<"$r"
check "the names arrived (Skwirl took its port from the environment)" \
  bash -c "grep -q 'Squirrel Skwirl ready to go' '$TMP/p2.err' && grep -q 'Connecting to the Squirrel World at localhost:$PORT' '$TMP/p2.err'"

# The forager alone (projects/squirrels/forager-main.scm), on the actions clock: it maps the
# world, gathers four acorns on one cell and wins, the same way every time.
start_server solo "$SERVER" 0 --seed 87 --clock actions --idle 60 --pace 8 --view none || exit 1
(cd "$TMP" && timeout 90 "$ERGO" -f "$SQ/forager-main.scm" -m "$PORT" >"$TMP/forager.out" 2>"$TMP/forager.err")
status=$?
check "the forager ends when it has won: status 0" [ "$status" = 0 ]
wait_game "$PID"
check "... and so does the game" [ "$STATUS" = 0 ]
check "the log says so" grep -q 'Nutty wins at time [0-9]*: 4 acorns at' "$TMP/solo.log"
check "the result line: won, after eating two acorns on the way" \
  grep -qF '(squirrel-world (seed 87) (time 7772) (end won) (winner Nutty) (squirrels (Nutty won (acorns 0) (eaten 2) (energy 307) (actions 657))' "$TMP/solo.out"
check "it never walked into a wall" bash -c "! grep -q 'walks into a wall' '$TMP/solo.log'"

# A bad port is a clear error.
(cd "$TMP" && timeout 20 "$ERGO" -f "$SQ/simple-main.scm" -m eighty >"$TMP/bad.out" 2>"$TMP/bad.err")
status=$?
check "a port that is not a number: a failing status" [ "$status" != 0 ]
check "... and a message" grep -q "not a port number: eighty" "$TMP/bad.err"
if [ "$FAILS" -gt 0 ]; then for f in "$TMP"/*.err "$TMP"/*.out; do echo "--- $f"; tail -5 "$f"; done; fi
finish
