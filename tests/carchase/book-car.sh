#!/bin/bash
# book-car.sh SOURCE-DIR ERGO CARCHASE-SERVER — the book's u3d-car.scm (Figure 9.9) run by the
# project's one command (play.sh) against the headless game, the scripted chaser and a fixed
# seed, over loopback on the book's port 8123: the car moves, a turn follows the first
# obstacle report, and the game ends with its result line.
. "$(dirname "$0")/lib.sh"

play book 1 40
check "ergo connects to the game" grep -q "Connecting to the Unity 3d engine on port 8123" "$TMP/err"
check "the game starts with the driver" grep -q "carchase-server: the game starts" "$TMP/err"
check "the book's car sends go! first" bash -c "grep -m1 '^Sending ' '$TMP/out' | grep -qx 'Sending go!'"
check "... and the game performs it" grep -qE 'carchase-server: [0-9.]+ s: JoyRide go!$' "$TMP/err"
result=$(grep '^JoyRide survived' "$TMP/out")
check "the game ends with a result line ($result)" \
  bash -c "[[ '$result' =~ ^JoyRide\ survived\ [0-9]+\.[0-9]{2}\ s\ \([0-9]+\ frames,\ [0-9]+\ units\):\ the\ (Patrol\ car\ touched\ its\ rear\ bumper|time\ limit\ was\ reached)$ ]]"
units=$(sed -n 's/.* frames, \([0-9]*\) units).*/\1/p' <<<"$result")
check "the car has moved ($units units)" [ "${units:-0}" -gt 100 ]
check "the driver ends when the game closes" grep -q "The game has closed the connection" "$TMP/err"

# The first report of an object, then the commands that follow it.
first=$(grep -n -m1 -E 'look-ahead \(object-detect! [0-9]+\.[0-9]+\)' "$TMP/events" | cut -d: -f1)
check "an obstacle is reported" [ -n "$first" ]
report=$(sed -n "${first}p" "$TMP/events")
distance=$(sed -n 's/.*(object-detect! \([0-9.]*\))$/\1/p' <<<"$report")
next=$(tail -n +"$first" "$TMP/events" | grep -m1 -o 'JoyRide [a-z!-]*$')
if awk -v d="$distance" 'BEGIN { exit !(d < 20) }'; then want="JoyRide stop!"; else want="JoyRide right-turn!"; fi
check "the command after the report at $distance is the book's ($want; got $next)" [ "$next" = "$want" ]
turn_at=$(tail -n +"$first" "$TMP/events" | grep -m1 'JoyRide right-turn!' | sed -n 's/^\([0-9.]*\) s: .*/\1/p')
report_at=$(sed -n 's/^\([0-9.]*\) s: .*/\1/p' <<<"$report")
check "... and the car turns within a game second of the report ($report_at s, then $turn_at s)" \
  awk -v a="$report_at" -v b="${turn_at:-999}" 'BEGIN { exit !(b - a >= 0 && b - a <= 1) }'
check "ergo received the report" grep -qF "Received (object-detect! $distance)" "$TMP/out"
if [ "$FAILS" -gt 0 ]; then echo "--- stdout"; tail -20 "$TMP/out"; echo "--- stderr"; tail -30 "$TMP/err"; fi
finish
