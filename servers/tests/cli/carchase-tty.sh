#!/bin/bash
# carchase-tty.sh CARCHASE-SERVER — the CarChase terminal view in a real terminal (tmux): the
# field with both cars, the status lines, a driver's commands shown, the arrow keys
# driving the Patrol car, q to quit and the terminal given back; the end of a game on
# the screen; a terminal too small for the view.
#
# Robust on a loaded machine: every look at the screen waits (tmux may show a frame
# half drawn), and the game the keys drive runs at a quarter of real time, so that
# the cars are still moving (not yet against a wall) for many seconds of wall time;
# each game has a tmux server of its own (new_terminal).
SERVER=$1
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/tmux.sh"

# start_in_terminal COLUMNS ROWS COMMAND: the command in a new terminal, its stderr
# in $TMP/err; its exit status goes to $TMP/status as EXIT=N when it ends.
start_in_terminal() {
  rm -f "$TMP/status" "$TMP/err"
  tm new-session -d -x "$1" -y "$2" "$3 2>'$TMP/err'; echo EXIT=\$? >'$TMP/status'; sleep 60"
}
game_port() {  # the port the game in the terminal listens on, from its log
  wait_until 15 grep -q 'listening on' "$TMP/err" &&
    sed -n 's/.*listening on [0-9.]*:\([0-9]*\)$/\1/p' "$TMP/err" | head -1
}
# whole_frame: the screen shows a whole frame of 40 rows: the field's top edge on the
# first row, its bottom edge, the three status lines, the help last.
whole_frame() {
  shows_match 'arrows drive the Patrol car' &&
    head -1 "$TMP/screen" | grep -qE '^\+-{20,}\+$' &&
    [ "$(grep -cE '^\+-{20,}\+$' "$TMP/screen")" = 2 ] &&
    sed -n 40p "$TMP/screen" | grep -q 'arrows drive the Patrol car'
}
# cars_and_rocks: the field shows the JoyRide car, the Patrol car and rocks.
cars_and_rocks() {
  shows_match '\|.*J' && grep -qE '^\|.*P' "$TMP/screen" && grep -qE '^\|.*#' "$TMP/screen"
}

start_in_terminal 100 40 "'$SERVER' 0 --seed 4 --speed 0.25"
PORT=$(game_port)
check "the game listens (port $PORT)" [ -n "$PORT" ]
check "the view is a whole frame, edge to edge of the terminal" wait_until 15 whole_frame
check "... the JoyRide car, the Patrol car and rocks" wait_until 15 cars_and_rocks
check "... the clock, stopped before a driver comes" screen_matches '^CarChase  0\.00 s  JoyRide 0 u/s  Patrol 0 u/s'
check "... where it waits for a driver" screen_has "driver: waiting on 127.0.0.1:$PORT | last: none | report: none"
check "... and how to drive the Patrol car" screen_has "arrows drive the Patrol car"

exec 3<>"/dev/tcp/127.0.0.1/$PORT"
check "a driver comes: the view says so" screen_has 'driver: driver 1 connected | last: none'
printf 'go!\n' >&3
check "... and shows its last command" screen_has 'last: go!'
check "... and the JoyRide car's speed" screen_matches 'JoyRide [1-9][0-9]* u/s'
check "... the clock runs" screen_matches '^CarChase  [0-9]+\.[0-9]*[1-9][0-9]* s'
tm send-keys -t 0 Up
check "the up arrow drives the Patrol car forward" screen_matches 'Patrol [1-9][0-9]* u/s'
tm send-keys -t 0 Space
tm send-keys -t 0 q
wait_status 15
check "q quits with status 0" grep -qx "EXIT=0" "$TMP/status"
check "... the terminal is given back, with the result line on it" \
  screen_matches '^JoyRide survived [0-9.]+ s \([0-9]+ frames, [0-9]+ units\): the game was stopped$'
check "... and the view gone" bash -c "! grep -q 'driver: ' '$TMP/screen'"
check "... the driver's connection is closed" eof_on 3
exec 3<&-
new_terminal

# The end of a game stays on the screen until q.
start_in_terminal 100 40 "'$SERVER' 0 --seed 1 --speed 25 --patrol chaser"
PORT=$(game_port)
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
check "a caught JoyRide car: the result on the screen" \
  screen_matches 'JoyRide survived [0-9.]+ s .*: the Patrol car touched its rear bumper -- q quits'
check "... the game waits for q" bash -c "sleep 0.3; [ ! -s '$TMP/status' ]"
tm send-keys -t 0 q
wait_status 15
check "... then exits with status 0" grep -qx "EXIT=0" "$TMP/status"
exec 3<&-
new_terminal

start_in_terminal 50 10 "'$SERVER' 0"
wait_status 15
check "a terminal too small for the view: status 2" grep -qx "EXIT=2" "$TMP/status"
check "... and why" grep -q "the terminal (50x10) is smaller than the 60x16 the view needs (try --view lines)" "$TMP/err"
finish
