#!/bin/bash
# carchase-tty.sh CARCHASE-SERVER — the CarChase terminal view in a real terminal (tmux): the
# field with both cars, the status lines, a driver's commands shown, the arrow keys
# driving the Patrol car, q to quit and the terminal given back; the end of a game on
# the screen; a terminal too small for the view.
SERVER=$1
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/tmux.sh"

# (these take an extended regex, where tmux.sh's take a fixed string)
shows() { tm capture-pane -p -t 0 >"$TMP/screen" 2>/dev/null && grep -qE -- "$1" "$TMP/screen"; }
screen_has() {  # screen_has REGEX: waits (at most 15 s) until the terminal shows it
  wait_until 15 shows "$1" && return 0
  echo "the screen never showed '$1'; it shows:"; cat "$TMP/screen"
  return 1
}
# start_in_terminal COLUMNS ROWS COMMAND: the command in a new terminal, its stderr
# in $TMP/err; its exit status goes to $TMP/status as EXIT=N when it ends.
start_in_terminal() {
  rm -f "$TMP/status" "$TMP/err"
  tm new-session -d -x "$1" -y "$2" "$3 2>'$TMP/err'; echo EXIT=\$? >'$TMP/status'; sleep 60"
}
game_port() {  # the port the game in the terminal listens on, from its log
  wait_until 10 grep -q 'listening on' "$TMP/err" &&
    sed -n 's/.*listening on [0-9.]*:\([0-9]*\)$/\1/p' "$TMP/err" | head -1
}

start_in_terminal 100 40 "'$SERVER' 0 --seed 4"
PORT=$(game_port)
check "the game listens (port $PORT)" [ -n "$PORT" ]
check "the view shows the field's edge" screen_has '^\+-{20,}\+$'
check "... the JoyRide car, the Patrol car and rocks" \
  bash -c "grep -q J '$TMP/screen' && grep -q P '$TMP/screen' && grep -q '#' '$TMP/screen'"
check "... the clock, stopped before a driver comes" grep -qE '^CarChase  0\.00 s  JoyRide 0 u/s  Patrol 0 u/s' "$TMP/screen"
check "... where it waits for a driver" grep -qF "driver: waiting on 127.0.0.1:$PORT | last: none | report: none" "$TMP/screen"
check "... and how to drive the Patrol car" grep -qF "arrows drive the Patrol car" "$TMP/screen"

exec 3<>"/dev/tcp/127.0.0.1/$PORT"
check "a driver comes: the view says so" screen_has 'driver: driver 1 connected \| last: none'
printf 'go!\n' >&3
check "... and shows its last command" screen_has 'last: go!'
check "... and the JoyRide car's speed" screen_has 'JoyRide [1-9][0-9]* u/s'
tm send-keys -t 0 Up
check "the up arrow drives the Patrol car forward" screen_has 'Patrol [1-9][0-9]* u/s'
tm send-keys -t 0 Space
tm send-keys -t 0 q
wait_status 10
check "q quits with status 0" grep -qx "EXIT=0" "$TMP/status"
check "... the terminal is given back, with the result line on it" \
  screen_has '^JoyRide survived [0-9.]+ s \([0-9]+ frames, [0-9]+ units\): the game was stopped$'
check "... and the view gone" bash -c "! grep -q 'driver: ' '$TMP/screen'"
check "... the driver's connection is closed" eof_on 3
exec 3<&-
new_terminal

# The end of a game stays on the screen until q.
start_in_terminal 100 40 "'$SERVER' 0 --seed 1 --speed 25 --patrol chaser"
PORT=$(game_port)
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
check "a caught JoyRide car: the result on the screen" \
  screen_has 'JoyRide survived [0-9.]+ s .*: the Patrol car touched its rear bumper -- q quits'
check "... the game waits for q" bash -c "sleep 0.3; [ ! -s '$TMP/status' ]"
tm send-keys -t 0 q
wait_status 10
check "... then exits with status 0" grep -qx "EXIT=0" "$TMP/status"
exec 3<&-
new_terminal

start_in_terminal 50 10 "'$SERVER' 0"
wait_status 10
check "a terminal too small for the view: status 2" grep -qx "EXIT=2" "$TMP/status"
check "... and why" grep -q "the terminal (50x10) is smaller than the 60x16 the view needs (try --view lines)" "$TMP/err"
finish
