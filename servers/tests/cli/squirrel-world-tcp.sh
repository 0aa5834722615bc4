#!/bin/bash
# squirrel-world-tcp.sh SERVER — the Squirrel World over real loopback sockets, with bash
# clients: the protocol, four squirrels at once, a fifth refused, garbage and a vanishing
# client costing only their own squirrels, the clock (durations, --players, starving, the
# time limit), the result line, a reproducible world, bad command lines.
SERVER=$1
. "$(dirname "$0")/lib.sh"

# ask FD ACTION: sends one action, reads its answer into REPLY.
ask() { printf '%s\n' "$2" >&"$1" && read_reply "$1"; }
# answers FD ACTION PATTERN: the answer to ACTION matches the extended regex PATTERN.
answers() {
  ask "$1" "$2" || { echo "no answer to $2"; return 1; }
  [[ $REPLY =~ $3 ]] || { echo "$2 -> '$REPLY', not /$3/"; return 1; }
}
# closed FD: the server has closed the connection (end of file within 5 s).
closed() { local line; ! IFS= read -r -t 5 -u "$1" line; }
result() { grep -m1 '^(squirrel-world ' "$TMP/$1.out"; }
LEGAL='^\(left right forward pick drop eat build feel look smell listen quit\)$'

# --- One squirrel: the protocol ---------------------------------------------------------
# (on the actions clock, so that the energy does not depend on how fast this script runs)
start_server one "$SERVER" 0 --seed 5 --clock actions --view none || exit 1
check "the seed is logged" grep -qx 'squirrel-world: seed 5' "$TMP/one.log"
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
check "the first client is Nutty" [ "$REPLY" = Nutty ]
check "feel: full energy" answers 3 feel '^100$'
check "look: nothing ahead of Nutty at the start (seed 5)" answers 3 look '^nothing$'
check "smell: (acorns squirrels)" answers 3 smell '^\([0-9]+ 0\)$'
check "listen: nobody around" answers 3 listen '^\(\)$'
check "left" answers 3 left '^ok$'
check "forward into the west edge fails" answers 3 forward '^fail$'
check "... and costs 750 of 3000: 2145 left after 105 ticks of actions, 72%" answers 3 feel '^72$'
check "an unknown action is answered with the legal ones" answers 3 fly "$LEGAL"
check "so is a list" answers 3 '(forward 2)' "$LEGAL"
check "right" answers 3 right '^ok$'
check "build a wall ahead (north)" answers 3 build '^ok$'
check "look sees it" answers 3 look '^wall$'
check "building again fails" answers 3 build '^fail$'
check "eat with empty paws fails" answers 3 eat '^fail$'
check "drop with empty paws fails" answers 3 drop '^fail$'
check "quit" answers 3 quit '^ok$'
check "... and the server closes the connection" closed 3
exec 3<&-
wait_exit "$PID"
check "the game is over when its only squirrel has quit: exit 0" [ "$STATUS" = 0 ]
check "the result line names how each squirrel ended" \
  grep -qE '^\(squirrel-world \(seed 5\) \(time [0-9]+\) \(end empty\) \(winner #f\) \(squirrels \(Nutty quit \(acorns 0\) \(eaten 0\) \(energy 0\) \(actions 16\)\) \(Skwirl absent' "$TMP/one.out"
check "Nutty's bump and its wall are in the log" \
  bash -c "grep -q 'Nutty walks into a wall west of (0 29)' '$TMP/one.log' && grep -q 'Nutty builds a wall north of (0 29)' '$TMP/one.log'"

# The same seed makes the same world; another seed another.
walls() { grep -o 'a wall from .*' "$TMP/$1.log"; }
start_server again "$SERVER" 0 --seed 5 --view none || exit 1
kill "$PID"
start_server other "$SERVER" 0 --seed 6 --view none || exit 1
kill "$PID"
check "the same seed gives the same walls" diff <(walls one) <(walls again)
check "another seed gives other walls" bash -c "! diff -q <(grep -o 'a wall from .*' '$TMP/one.log') <(grep -o 'a wall from .*' '$TMP/other.log') >/dev/null"
# state PORT: the world as the browser view serves it (/state: walls, acorns, squirrels).
state() {
  local body
  exec 8<>"/dev/tcp/127.0.0.1/$1" || return 1
  printf 'GET /state HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n' >&8
  body=$(timeout 10 cat <&8 | sed '1,/^\r*$/d')
  exec 8<&-
  printf '%s\n' "$body"
}
# web_port NAME: the browser view's port, from the server's log.
web_port() { sed -n 's|.*the browser view is at http://127.0.0.1:\([0-9]*\)/$|\1|p' "$TMP/$1.log"; }
start_server random "$SERVER" 0 --view web --web-port 0 || exit 1
seed=$(sed -n 's/^squirrel-world: seed \([0-9]*\)$/\1/p' "$TMP/random.log")
state "$(web_port random)" >"$TMP/random.json"
kill "$PID"
start_server replay "$SERVER" 0 --seed "$seed" --view web --web-port 0 || exit 1
state "$(web_port replay)" >"$TMP/replay.json"
kill "$PID"
check "without --seed, the seed drawn is logged ($seed)" [ -n "$seed" ]
check "... and given back with --seed, it makes the same world: walls, acorns, squirrels (/state)" \
  bash -c "grep -q '\"acorns\":\[\[' '$TMP/random.json' && diff '$TMP/random.json' '$TMP/replay.json'"
check "... the same walls in the log" diff <(walls random) <(walls replay)

# --- Four squirrels at once, a fifth refused, garbage, a vanishing client ---------------
start_server four "$SERVER" 0 --seed 9 --speed 10 --energy 1000000 --players 4 --view none || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3; n1=$REPLY
printf 'feel\n' >&3
IFS= read -r -t 0.4 -u 3 early; status=$?
check "with --players 4, nothing is answered before the fourth squirrel comes" [ "$status" -gt 128 ]
# (energy 1000000: none of them starves, however slowly this script runs)
exec 4<>"/dev/tcp/127.0.0.1/$PORT"; read_reply 4; n2=$REPLY
exec 5<>"/dev/tcp/127.0.0.1/$PORT"; read_reply 5; n3=$REPLY
exec 6<>"/dev/tcp/127.0.0.1/$PORT"; read_reply 6; n4=$REPLY
check "the squirrels are given out in order ($n1 $n2 $n3 $n4)" [ "$n1 $n2 $n3 $n4" = "Nutty Skwirl Edgy Wally" ]
read_reply 3
check "then the first answer comes (feel -> $REPLY)" [ "$REPLY" = 100 ]
wait_log four 'the clock starts with 4 squirrels'
exec 7<>"/dev/tcp/127.0.0.1/$PORT"
IFS= read -r -t 5 -u 7 line
check "a fifth client is told it is refused" [ "$line" = '(refused "already serving 4 clients")' ]
check "... and closed at once" closed 7
exec 7<&-
check "... and the log says why" grep -q 'refusing a connection from 127.0.0.1:[0-9]*: already serving 4 clients' "$TMP/four.log"
check "all four answer at once" bash -c '
  for fd in 3 4 5 6; do printf "look\n" >&$fd; done
  for fd in 3 4 5 6; do IFS= read -r -t 5 -u $fd a || exit 1; [[ $a = nothing || $a = wall ]] || exit 1; done'
printf '(unbalanced\n' >&4
check "Skwirl's client sends garbage: its connection is closed" closed 4
exec 4<&-
wait_log four 'sent garbage and loses Skwirl'
check "... and the three others play on" bash -c '
  for fd in 3 5 6; do printf "feel\n" >&$fd; done
  for fd in 3 5 6; do IFS= read -r -t 5 -u $fd a || exit 1; [[ $a =~ ^[0-9]+$ ]] || exit 1; done'
printf 'listen\n' >&5
exec 5<&-   # Edgy's client vanishes in the middle of an action
wait_log four 'Edgy is out of the game: its client went away'
check "Nutty plays on" answers 3 smell '^\([0-9]+ 0\)$'
check "Wally plays on" answers 6 feel '^[0-9]+$'
check "Wally hears nobody: the others are far, or gone" answers 6 listen '^\(\)$'
check "Nutty quits" answers 3 quit '^ok$'
exec 3<&-
exec 6<&-
wait_exit "$PID"
check "the game ends when the last squirrel is gone" [ "$STATUS" = 0 ]
r=$(result four)
echo "result: $r"
check "the result: Nutty quit, Skwirl expelled, Edgy and Wally disconnected" \
  grep -qE '\(end empty\) \(winner #f\) \(squirrels \(Nutty quit .*\) \(Skwirl expelled .*\) \(Edgy disconnected .*\) \(Wally disconnected .*\)\)\)$' <<<"$r"

# --- The clock --------------------------------------------------------------------------
start_server slow "$SERVER" 0 --seed 1 --view none || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
t0=$(date +%s%N)
ask 3 eat
t1=$(date +%s%N)
ms=$(((t1 - t0) / 1000000))
check "at speed 1, eat (60 ticks of 1/80 s) is answered after 0.75 s (took $ms ms)" [ "$ms" -ge 740 ]
exec 3<&-
wait_exit "$PID"

start_server hungry "$SERVER" 0 --seed 1 --speed 20 --energy 40 --view none || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
sleep 0.2   # 40 ticks at 1600 a second are 25 ms
printf 'feel\n' >&3
check "a squirrel whose energy runs out is closed" closed 3
exec 3<&-
wait_exit "$PID"
check "the result says it starved" grep -qE '\(end empty\) \(winner #f\) \(squirrels \(Nutty starved ' "$TMP/hungry.out"
check "... and so does the log" grep -q 'Nutty starved at time' "$TMP/hungry.log"

start_server limit "$SERVER" 0 --seed 1 --speed 100 --time-limit 200 --view none || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
check "at the time limit the connections are closed" closed 3
exec 3<&-
wait_exit "$PID"
check "the result: ended by time at 200, Nutty still playing" \
  grep -qE '^\(squirrel-world \(seed 1\) \(time 200\) \(end time\) \(winner #f\) \(squirrels \(Nutty playing ' "$TMP/limit.out"

start_server stopped "$SERVER" 0 --seed 3 --view none || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
kill -TERM "$PID"
wait_exit "$PID"
check "SIGTERM ends the game: status 0" [ "$STATUS" = 0 ]
check "... with a result line (end stopped)" grep -qE '\(end stopped\).*\(Nutty playing ' "$TMP/stopped.out"
exec 3<&-

# --- The actions clock: each squirrel's own, moved only by its actions -------------------
start_server acts "$SERVER" 0 --seed 1 --clock actions --pace 8 --view none || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
t0=$(date +%s%N)
for i in 1 2 3 4 5 6 7 8 9 10; do ask 3 left; done
ask 3 eat
t1=$(date +%s%N)
check "with the actions clock, answers come at once (11 took $(((t1 - t0) / 1000000)) ms)" [ $(((t1 - t0) / 1000000)) -lt 2000 ]
check "... and time is what the actions took: 10 lefts and an eat, 9 + 9 ... + 69 = 159 ticks: 95%" \
  answers 3 feel '^95$'
exec 3<&-
wait_exit "$PID"
check "the result has the time of the squirrel's clock when it left: 158 + 9" grep -qE '^\(squirrel-world \(seed 1\) \(time 167\) \(end empty\)' "$TMP/acts.out"

start_server short "$SERVER" 0 --seed 1 --clock actions --energy 50 --view none || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
n=0
while ask 3 left; do n=$((n + 1)); done
check "energy 50, 9 ticks an action: six answers, then the squirrel starves ($n)" [ "$n" = 6 ]
exec 3<&-
wait_exit "$PID"
check "... at time 50" grep -qE '\(time 50\) \(end empty\) \(winner #f\) \(squirrels \(Nutty starved ' "$TMP/short.out"

start_server limit2 "$SERVER" 0 --seed 1 --clock actions --time-limit 100 --view none || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
n=0
while ask 3 left; do n=$((n + 1)); done
check "time limit 100: twelve answers (the last one at 100), then the end ($n)" [ "$n" = 12 ]
exec 3<&-
wait_exit "$PID"
check "... ended by time, Nutty still playing with 3000 - 108 left" \
  grep -qE '\(time 100\) \(end time\) \(winner #f\) \(squirrels \(Nutty playing \(acorns 0\) \(eaten 0\) \(energy 2900\) \(actions 12\)\)' "$TMP/limit2.out"

start_server idle "$SERVER" 0 --seed 1 --clock actions --idle 0.5 --view none || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
read_reply 3
check "nobody acting for --idle seconds ends the game" closed 3
exec 3<&-
wait_exit "$PID"
check "... (end idle)" grep -q '(end idle)' "$TMP/idle.out"

# --- Errors -----------------------------------------------------------------------------
start_server holder "$SERVER" 0 --view none --quiet || exit 1
"$SERVER" "$PORT" --view none >"$TMP/out" 2>"$TMP/err"
status=$?
check "a taken port: exit status 1" [ "$status" = 1 ]
check "... with a clear message" grep -q "cannot listen on 127.0.0.1:$PORT: the port is already taken" "$TMP/err"
for bad in "--speed 0" "--players 5" "--view bogus" "--web-port 9000" "--seed x" "1 --port 2" "--energy 0" \
           "--clock fast" "--clock actions --speed 2" "--pace 3"; do
  # shellcheck disable=SC2086
  "$SERVER" $bad 2>"$TMP/err" >/dev/null; status=$?
  check "usage error: $bad (status 2)" [ "$status" = 2 ]
done
check "--help names the options" bash -c "'$SERVER' --help | grep -q -- '--players N'"
finish
