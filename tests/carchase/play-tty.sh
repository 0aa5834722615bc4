#!/bin/bash
# play-tty.sh SOURCE-DIR ERGO CARCHASE-SERVER — the project's one command in a real terminal
# (tmux): play.sh shows the game's view, the book's driver connects and drives, the arrow
# keys drive the Patrol car, and q ends the game, the driver and play.sh.
. "$(dirname "$0")/lib.sh"
SOCK="$TMP/tmux.sock"
tm() { tmux -S "$SOCK" "$@"; }
trap 'tm kill-server 2>/dev/null; cleanup' EXIT
shows() { tm capture-pane -p -t 0 >"$TMP/screen" 2>/dev/null && grep -qE -- "$1" "$TMP/screen"; }
screen_has() {
  wait_until 15 shows "$1" && return 0
  echo "the screen never showed '$1'; it shows:"; cat "$TMP/screen"
  return 1
}

tm new-session -d -x 100 -y 40 \
  "'$SRC/projects/carchase/play.sh' --seed 1 2>'$TMP/err'; echo EXIT=\$? >'$TMP/status'; sleep 60"
check "play.sh shows the game, with the book's driver connected" screen_has 'driver: driver 1 connected'
check "... driving" screen_has 'last: (go!|right-turn!|stop!|straight!)'
check "... and the Patrol car at the keys" grep -qF "arrows drive the Patrol car" "$TMP/screen"
tm send-keys -t 0 Up
check "the up arrow drives the Patrol car" screen_has 'Patrol [1-9][0-9]* u/s'
tm send-keys -t 0 q
wait_until 15 test -s "$TMP/status"
check "q ends the game, the driver and play.sh: status 0" grep -qx "EXIT=0" "$TMP/status"
check "... with the result line on the terminal" screen_has '^JoyRide survived [0-9.]+ s .*: the game was stopped$'
if [ "$FAILS" -gt 0 ]; then echo "--- stderr"; tail -20 "$TMP/err"; fi
finish
