#!/bin/bash
# evasive-car.sh SOURCE-DIR ERGO CARCHASE-SERVER — the project's own driver, evasive-car.scm,
# against the headless game and the scripted chaser on the book's port: it circles
# (go! then left-turn!), backs away turning right from what comes close (reverse! then
# right-turn! after a report under 25), circles again once clear, and the game ends with
# its result line.
. "$(dirname "$0")/lib.sh"

play evasive 1 20
check "the driver starts circling: go!, then left-turn!" \
  bash -c "[ \"\$(grep '^Sending ' '$TMP/out' | head -2 | tr '\n' ' ')\" = 'Sending go! Sending left-turn! ' ]"
check "the game ends with a result line" grep -qE '^JoyRide survived [0-9.]+ s \([0-9]+ frames, [1-9][0-9]* units\): ' "$TMP/out"

# After a report of something close, the next two commands back away turning right;
# after the next all-clear, the car drives and circles again.
sed -i -E 's/^[0-9.]+ s: //' "$TMP/events"
close=$(awk '/^look-ahead \(object-detect! [0-9.]+\)$/ { d = $3; sub(/\)/, "", d); if (d + 0 > 0 && d + 0 < 25) { print NR; exit } }' "$TMP/events")
check "something comes close" [ -n "$close" ]
after=$(tail -n +"$close" "$TMP/events" | grep '^JoyRide' | head -2 | tr '\n' ' ')
check "... the car backs away turning right ($after)" [ "$after" = "JoyRide reverse! JoyRide right-turn! " ]
clear=$(tail -n +"$close" "$TMP/events" | grep -n -m1 '^look-ahead (object-detect! 0)$' | cut -d: -f1)
again=$(tail -n +"$((close + clear - 1))" "$TMP/events" | grep '^JoyRide' | head -2 | tr '\n' ' ')
check "... and circles again once clear ($again)" [ "$again" = "JoyRide go! JoyRide left-turn! " ]
if [ "$FAILS" -gt 0 ]; then echo "--- stdout"; tail -20 "$TMP/out"; echo "--- events"; head -40 "$TMP/events"; fi
finish
