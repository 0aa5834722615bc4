#!/bin/bash
# elevator-tty.sh ERGO ELEVATOR-SERVER SOURCE-DIR — the animation, in a real terminal
# (tmux): the shaft with the floor numbers, the call buttons, the car, and q to quit.
# tmux comes from tests/setup.sh; without it the test fails.
ERGO=$1 ELEV=$2 SRC=$3
command -v tmux >/dev/null || { echo "FAIL - cannot run: tmux is not installed (tests/setup.sh installs it)"; exit 1; }
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/tmux.sh"

# start_in_terminal ROWS COMMAND: runs the shell command in a new terminal of
# 80 columns and ROWS rows, its stderr in $TMP/err; when it ends, its exit
# status is written to $TMP/status as EXIT=N.
start_in_terminal() {
  rm -f "$TMP/status"
  tm new-session -d -x 80 -y "$1" "$2 2>'$TMP/err'; echo EXIT=\$? >'$TMP/status'; sleep 60"
}


# The actions come through a pipe held open, so the first screen is stable.
mkfifo "$TMP/actions"
start_in_terminal 30 "'$ELEV' --speed 20 <'$TMP/actions'"
exec 3>"$TMP/actions"
check "the first screen waits for actions" screen_has "waiting for actions on standard input"
check "the car is on floor 7" grep -qE '^ +7 +\|\[ 7 \]\|$' "$TMP/screen"
check "the call buttons of floors 3 and 5 are on" \
  bash -c "grep -qE '^ +3 +o \\|' '$TMP/screen' && grep -qE '^ +5 +o \\|' '$TMP/screen'"
check "floor 10 is drawn" grep -qE '^ +10 +\|' "$TMP/screen"
check "the help line says q quits" grep -qF "q quits" "$TMP/screen"

printf '((down 3) (turnoff 3))\n' >&3
check "the actions are animated to the end" screen_has "done: 2 actions; the car is at floor 3"
check "the car is on floor 3" grep -qE '^ +3 +\|\[ 3 \]\|$' "$TMP/screen"
check "button 3 is off, button 5 on" \
  bash -c "grep -qE '^ +3 +\\|' '$TMP/screen' && grep -qE '^ +5 +o \\|' '$TMP/screen'"
tm send-keys -t 0 q
wait_status 10
check "q quits with status 0" grep -qx "EXIT=0" "$TMP/status"
check "the terminal is given back, with a last word on stderr" \
  grep -q "quit after 2 actions; the car is at floor 3; buttons on: 5" "$TMP/err"
exec 3>&-
new_terminal

# The command of the README: ergo's plan piped into the animation.
start_in_terminal 30 \
  "cd '$SRC' && '$ERGO' -f examples/basic-elevator.scm -m | '$ELEV' --speed 20 --exit-when-done"
wait_status 20
check "ergo | elevator-server --exit-when-done ends by itself, status 0" grep -qx "EXIT=0" "$TMP/status"
check "... after the five actions, at floor 1" grep -q "5 actions done; the car is at floor 1; buttons on: none" "$TMP/err"

# A malformed plan: the terminal is restored and the error printed.
start_in_terminal 30 "echo '((down 3) (up 2))' | '$ELEV' --speed 20"
wait_status 10
check "an illegal plan in a terminal: status 1" grep -qx "EXIT=1" "$TMP/status"
check "... and the error on stderr" grep -q "action 2, (up 2): the car is then at floor 3" "$TMP/err"

# A terminal too small for the shaft falls back to lines.
start_in_terminal 8 "echo '((up 8))' | '$ELEV'"
wait_status 10
check "a small terminal: status 0" grep -qx "EXIT=0" "$TMP/status"
check "... lines instead of the animation" screen_has "(up 8): the car is at floor 8; buttons on: 3 5"
check "... and a warning that says why" grep -q "the terminal (8 rows) is too small for 10 floors" "$TMP/err"
finish
