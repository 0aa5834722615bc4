#!/bin/bash
# squirrel-world-tty.sh SERVER — the Squirrel World's terminal view in a real terminal (tmux):
# the board (edges, walls, acorns, squirrels with their heading), the squirrels' lines,
# moves as clients play, the log under the board, a terminal too small, --hold, and q.
SERVER=$1
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/tmux.sh"
# cell X Y: what the board shows in cell (X,Y) (two characters: content, then what is east).
cell() { sed -n "$((3 + $2))p" "$TMP/screen" | cut -c$((2 + 2 * $1))-$((3 + 2 * $1)); }
# shows_cell X Y GLYPH: the content of cell (X,Y) is GLYPH now.
shows_cell() { tm capture-pane -p -t 0 >"$TMP/screen" && [ "$(cell "$1" "$2" | cut -c1)" = "$3" ]; }
screen_cell() {
  wait_until 15 shows_cell "$@" && return 0
  echo "cell ($1 $2) never showed '$3'; the screen:"; cat "$TMP/screen"
  return 1
}

# start_in_terminal COLUMNS ROWS COMMAND: runs the shell command in a new terminal; when
# it ends, its exit status is written to $TMP/status as EXIT=N.
start_in_terminal() {
  rm -f "$TMP/status"
  tm new-session -d -x "$1" -y "$2" "$3; echo EXIT=\$? >'$TMP/status'; sleep 60"
}
# port_of LOG: the game's port, once the log names it.
port_of() {
  wait_until 10 grep -qs 'listening on' "$1" || { echo "no port in $1:"; cat "$1"; return 1; }
  PORT=$(sed -n 's/.*listening on [0-9.]*:\([0-9]*\)$/\1/p' "$1" | head -1)
}

# Seed 5: walls on line y=5 from x=2 to 41, and on line x=3 from y=6 down to the bottom.
# Every game here has energy and time for far longer than the test, however slowly it runs
# (at speed 20, 10^6 ticks are 10 minutes): what it shows never depends on the machine's pace.
LONG="--energy 1000000 --time-limit 1000000"
start_in_terminal 110 45 "'$SERVER' 0 --seed 5 --speed 20 $LONG --view terminal >'$TMP/out' 2>'$TMP/log'"
port_of "$TMP/log" || exit 1
check "the header waits for a squirrel" screen_has "waiting for 1 more squirrel"
check "... names the seed and the time" grep -qF "time 0 of 1000000  speed 20  seed 5" "$TMP/screen"
check "... and says q quits" grep -qF "q quits" "$TMP/screen"
check "the top edge of the world is drawn" grep -qE '^ _{99} ?$' "$TMP/screen"
# (an acorn on the wall's row shows as its digit, so not every character is _)
check "a horizontal wall is drawn under row 4 (cells 2 to 40)" bash -c "
  [ \$(sed -n 7p '$TMP/screen' | cut -c6-82 | tr -cd _ | wc -c) -ge 70 ] &&
  [ \"\$(sed -n 7p '$TMP/screen' | cut -c2-5)\" = '. . ' ]"
check "a vertical wall runs east of column 2 (row 10)" [ "$(cell 2 10 | cut -c2)" = "|" ]
check "the east edge (row 10)" [ "$(cell 49 10 | cut -c2)" = "|" ]
check "the squirrels' lines: all absent" [ "$(grep -c ' absent ' "$TMP/screen")" = 4 ]
check "acorns are drawn as digits (24 in all)" bash -c "
  sed -n '3,32p' '$TMP/screen' | cut -c2- | sed 's/\\(.\\)./\\1/g' | grep -o '[0-9]' | awk '{ n += \$1 } END { exit n != 24 }'"

exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
check "Nutty appears in its corner, facing north" screen_cell 0 29 '^'
check "... and its line says it plays, with its energy" \
  bash -c "grep -qE '^\\^ Nutty +playing +at \\(0 29\\) +energy \\[#+ *\\] +[0-9]+%' '$TMP/screen'"
for a in forward forward forward right; do printf '%s\n' "$a" >&3; read_reply 3; done
check "Nutty moves up three cells and turns east" screen_cell 0 26 '>'
check "... leaving its corner empty" [ "$(cell 0 29 | cut -c1)" != '^' ]
exec 4<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 4
check "Skwirl appears at the top right, facing south" screen_cell 49 0 'v'
printf 'quit\n' >&4; read_reply 4
check "when Skwirl quits, it is gone from the board" screen_cell 49 0 '.'
check "... and its line says so" grep -qE '^v Skwirl +quit ' "$TMP/screen"
tm send-keys -t 0 q
wait_status 10
check "q ends the game and the server: status 0" grep -qx "EXIT=0" "$TMP/status"
check "the result line is on standard output (end stopped)" grep -q '^(squirrel-world (seed 5) .*(end stopped)' "$TMP/out"
check "Nutty's client is closed" bash -c "! IFS= read -r -t 5 -u 3 line"
exec 3<&- 4<&-
new_terminal

# With standard error on the terminal too, the log appears under the board.
start_in_terminal 110 45 "'$SERVER' 0 --seed 5 --speed 20 $LONG --view terminal --hold 2>&1 >'$TMP/out2' | tee '$TMP/log2' >/dev/null"
# (stderr is a pipe here, for the port; the next session checks the terminal case)
port_of "$TMP/log2" || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
printf 'quit\n' >&3; read_reply 3
check "--hold: after the game the board stays, saying it is over" screen_has "game over (empty)"
check "... and the result line is out already" wait_until 5 grep -q '(end empty)' "$TMP/out2"
tm send-keys -t 0 q
wait_status 10
check "... until q: status 0" grep -qx "EXIT=0" "$TMP/status"
exec 3<&-
new_terminal

start_in_terminal 110 45 "'$SERVER' 0 --seed 5 --speed 20 $LONG --view terminal --players 2 --no-color >'$TMP/out3'"
check "with stderr on the terminal, the board says where to connect" screen_has "squirrels connect to 127.0.0.1:"
PORT=$(grep -o 'squirrels connect to 127.0.0.1:[0-9]*' "$TMP/screen" | sed 's/.*://')
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
check "... and shows the log under it: a client's arrival" screen_has "client 1 plays Nutty"
check "--players 2: still waiting for one more" screen_has "waiting for 1 more squirrel"
check "--no-color: no escape sequences but the screen's own" \
  bash -c "! tmux -S '$SOCK' capture-pane -p -e -t 0 | grep -qF '31m'"
tm send-keys -t 0 q
wait_status 10
check "q: status 0" grep -qx "EXIT=0" "$TMP/status"
exec 3<&-
new_terminal

# Colours: each squirrel has its own.
start_in_terminal 110 45 "'$SERVER' 0 --seed 5 $LONG --view terminal >'$TMP/out4' 2>'$TMP/log4'"
port_of "$TMP/log4" || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
check "in colour, Nutty is drawn in red" \
  wait_until 10 bash -c "tmux -S '$SOCK' capture-pane -p -e -t 0 | grep -qF '31m^'"
tm send-keys -t 0 q
wait_status 10
exec 3<&-
new_terminal

# A terminal too small for the board says so, and the game goes on.
start_in_terminal 80 24 "'$SERVER' 0 --seed 5 $LONG --view terminal >'$TMP/out5' 2>'$TMP/log5'"
check "a small terminal: the view says what it needs" \
  screen_has "The terminal is 80 columns by 24 rows; the Squirrel World needs 101 by 38."
port_of "$TMP/log5" || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
check "... and the game is served meanwhile" bash -c "printf 'feel\n' >&3; IFS= read -r -t 5 -u 3 a && [[ \$a =~ ^[0-9]+\$ ]]"
tm send-keys -t 0 q
wait_status 10
check "... q still quits: status 0" grep -qx "EXIT=0" "$TMP/status"
exec 3<&-

# Without a terminal, the terminal view cannot be shown.
setsid "$SERVER" 0 --view terminal </dev/null >/dev/null 2>"$TMP/err"; status=$?
check "no terminal: status 1" [ "$status" = 1 ]
check "... and a clear message" grep -q "the terminal view needs a terminal" "$TMP/err"
finish
