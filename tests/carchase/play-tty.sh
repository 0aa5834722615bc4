#!/bin/bash
# play-tty.sh SOURCE-DIR ERGO CARCHASE-SERVER — the project's one command in a real terminal
# (tmux): play.sh shows the game's view, the book's driver connects and drives, the arrow
# keys drive the Patrol car, and q ends the game, the driver and play.sh.
#
# Robust on a loaded machine: every look at the screen waits, and the game runs at a
# quarter of real time, so that the Patrol car is still moving (not yet against a
# wall) for many seconds of wall time after the up arrow.
. "$(dirname "$0")/lib.sh"
. "$SRC/servers/tests/cli/tmux.sh"

tm new-session -d -x 100 -y 40 \
  "'$SRC/projects/carchase/play.sh' --seed 1 --speed 0.25 2>'$TMP/err'; echo EXIT=\$? >'$TMP/status'; sleep 60"
check "play.sh shows the game, with the book's driver connected" screen_has 'driver: driver 1 connected'
check "... driving" screen_matches 'last: (go!|right-turn!|stop!|straight!)'
check "... and the Patrol car at the keys" screen_has "arrows drive the Patrol car"
tm send-keys -t 0 Up
check "the up arrow drives the Patrol car" screen_matches 'Patrol [1-9][0-9]* u/s'
tm send-keys -t 0 q
wait_status 15
check "q ends the game, the driver and play.sh: status 0" grep -qx "EXIT=0" "$TMP/status"
check "... with the result line on the terminal" screen_matches '^JoyRide survived [0-9.]+ s .*: the game was stopped$'
if [ "$FAILS" -gt 0 ]; then echo "--- stderr"; tail -20 "$TMP/err"; fi
finish
