#!/bin/bash
# carchase-tcp.sh CARCHASE-SERVER — the headless CarChase game over real loopback sockets,
# driven by bash clients: the clock starts with the first driver, the car moves,
# reports come, and the faults (an unknown command, garbage, an overlong line, a
# second driver, a driver that vanishes) leave the game running and waiting for a
# new driver; the chaser, the time limit, SIGTERM, a taken port, bad options.
SERVER=$1
. "$(dirname "$0")/lib.sh"

# jpos NAME N: the JoyRide car's x and y in the Nth --trace line of LOG.
jpos() { sed -n 's/.*s: JoyRide at (\([-0-9.]*\), \([-0-9.]*\)).*/\1 \2/p' "$TMP/$1.log" | sed -n "${2}p"; }
traces() { grep -c 'JoyRide at' "$TMP/$1.log"; }
# more_traces NAME: waits until the log has more trace lines than now (the clock runs).
more_traces() {
  local before
  before=$(traces "$1")
  wait_until 10 bash -c "[ \$(grep -c 'JoyRide at' '$TMP/$1.log') -gt $before ]"
}

"$SERVER" 0 --patrol nobody >/dev/null 2>"$TMP/bad.err"
check "an unknown --patrol is a usage error (status 2)" [ $? = 2 ]
check "... that names the option" grep -q -- "--patrol: expected chaser, keyboard or parked, not 'nobody'" "$TMP/bad.err"
"$SERVER" 0 --speed 0 >/dev/null 2>"$TMP/bad.err"
check "--speed 0 is a usage error" [ $? = 2 ]
"$SERVER" 0 --patrol keyboard --view lines </dev/null >/dev/null 2>"$TMP/bad.err"
check "--patrol keyboard without a terminal is a usage error" [ $? = 2 ]

start_server game "$SERVER" 0 --seed 4 --patrol parked --speed 10 --trace --view lines --max-line 64 || exit 1
game=$PID
check "the log describes the game" grep -q "14 rocks, seed 4; the Patrol car is parked; speed x10.0" "$TMP/game.log"
sleep 0.3
check "the clock waits for the first driver" bash -c "! grep -q 'the game starts' '$TMP/game.log'"

exec 3<>"/dev/tcp/127.0.0.1/$PORT"
wait_log game 'driver 1 connected from 127.0.0.1'
check "the first driver starts the clock" wait_log game 'the game starts'
printf 'go!\n' >&3
check "go! is performed" wait_log game '[0-9.]+ s: JoyRide go!$'
seen=$(traces game)   # where the car was told to go, then two game seconds on
wait_until 10 bash -c "[ \$(grep -c 'JoyRide at' '$TMP/game.log') -ge $((seen + 2)) ]"
first=$(jpos game $((seen + 1))) second=$(jpos game $((seen + 2)))
check "the car moves ($first, then $second)" [ -n "$first" -a "$first" != "$second" ]

printf 'fly!\n(go! 3)\n' >&3
check "an unknown command is ignored, with a warning" wait_log game 'warning: driver 1: ignoring fly! is not a command of the JoyRide car'
printf 'stop!\n' >&3
check "... and the driver goes on driving" wait_log game 'JoyRide stop!'

exec 4<>"/dev/tcp/127.0.0.1/$PORT"
IFS= read -r -t 10 -u 4 line
check "a second driver is told why it is refused" grep -qE '^\(refused "driver 1 \(127\.0\.0\.1:[0-9]+\) is driving"\)$' <<<"$line"
IFS= read -r -t 10 -u 4 line; status=$?
check "... and closed at once" [ "$status" = 1 ]
check "... and the log says why" wait_log game 'refusing a connection from 127.0.0.1:[0-9]+: driver 1 \(127.0.0.1:[0-9]+\) is driving'
exec 4<&-

printf 'right-turn!\n\001\002garbage\n' >&3
check "garbage closes the driver's connection" wait_log game 'warning: driver 1 sent garbage \(a control character \(code 1\)'
check "... the driver sees the end of the stream" eof_on 3
exec 3<&-
check "... the command before the garbage was performed" wait_log game 'JoyRide right-turn!'
check "... the game waits for a new driver" wait_log game 'waiting for a new driver \(driver 1 has gone\)'
check "... and its clock runs on" more_traces game

exec 5<>"/dev/tcp/127.0.0.1/$PORT"
check "a new driver is taken" wait_log game 'driver 2 connected'
printf 'reverse!\n' >&5
check "... and drives" wait_log game 'JoyRide reverse!'
head -c 200 /dev/zero | tr '\0' x >&5
check "a line over --max-line is garbage too, before its newline comes" \
  wait_log game 'driver 2 sent garbage \(a line longer than the limit of 64 bytes\)'
check "... the driver sees the end of the stream" eof_on 5
exec 5<&-

exec 6<>"/dev/tcp/127.0.0.1/$PORT"
check "a third driver" wait_log game 'driver 3 connected'
printf 'go!\nleft-turn!\n' >&6
exec 6<&-
check "a driver that vanishes: its commands are still performed" wait_log game 'JoyRide left-turn!'
# (A reset, when a report was on its way, is a vanishing too.)
check "... the log says it has gone" wait_log game 'driver 3 \(127.0.0.1:[0-9]+\) is gone: (the driver closed the connection|the connection failed)'
check "... the clock runs on" more_traces game

timeout 10 "$SERVER" "$PORT" --view lines >/dev/null 2>"$TMP/taken.log"
check "a second game on the same port: status 1" [ $? = 1 ]
check "... saying the port is taken" grep -q "cannot listen on 127.0.0.1:$PORT: the port is already taken" "$TMP/taken.log"

kill -TERM "$game"
wait_exit "$game"
check "SIGTERM ends the game, status 0" [ "$STATUS" = 0 ]
check "... with the result line on stdout" \
  grep -qE '^JoyRide survived [0-9]+\.[0-9]{2} s \([0-9]+ frames, [0-9]+ units\): the game was stopped$' "$TMP/game.out"

# The look-ahead, in a game of its own: from its start the car drives straight
# into the field, so whatever the machine's load, something (a rock, the Patrol
# car or a wall) comes into the zone ahead of it.
start_server ahead "$SERVER" 0 --seed 4 --patrol parked --speed 10 --trace --view lines || exit 1
ahead=$PID
exec 7<>"/dev/tcp/127.0.0.1/$PORT"
printf 'go!\n' >&7
report=
for _ in 1 2 3 4 5 6; do
  IFS= read -r -t 10 -u 7 report || break
  [[ $report =~ ^\(object-detect!\ [0-9]+\.[0-9]+\)$ ]] && break
done
check "a driver driving straight on gets a look-ahead report ($report)" \
  bash -c "[[ '$report' =~ ^\(object-detect!\ [0-9]+\.[0-9]+\)\$ ]]"
check "... as the log shows" grep -qF "look-ahead $report" "$TMP/ahead.log"
kill -TERM "$ahead"
wait_exit "$ahead"
exec 7<&-

# The scripted chaser catches a JoyRide car that never moves; the result line says so.
start_server chase "$SERVER" 0 --seed 1 --speed 25 --view lines --quiet || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
wait_exit "$PID"
check "the chaser ends the game (status $STATUS)" [ "$STATUS" = 0 ]
check "... when it touches the rear bumper" \
  grep -qE '^JoyRide survived [0-9.]+ s \([0-9]+ frames, 0 units\): the Patrol car touched its rear bumper$' "$TMP/chase.out"
check "... and the driver's connection is closed" eof_on 3
exec 3<&-

# The time limit; --once.
start_server limit "$SERVER" 0 --seed 2 --speed 20 --time-limit 3 --patrol parked --view lines --quiet || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
printf 'go!\n' >&3
wait_exit "$PID"
check "the time limit ends the game, status 0" [ "$STATUS" = 0 ]
check "... with its result line" grep -qE '^JoyRide survived 3.00 s \(180 frames, [1-9][0-9]* units\): the time limit was reached$' "$TMP/limit.out"
exec 3<&-
start_server once "$SERVER" 0 --once --view lines || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
exec 3<&-
wait_exit "$PID"
check "--once ends the game when the first driver leaves" [ "$STATUS" = 0 ]
check "... with the result line" grep -q 'the game was stopped' "$TMP/once.out"
finish
