#!/bin/bash
# sonar-server.sh SERVER — the sonar robot over real loopback sockets: readings within the
# noise of the true distance, moves that change it, reproducible runs with a seed,
# garbage ignored, a second client, the port taken.
SERVER=$1
. "$(dirname "$0")/lib.sh"

# session FD N FILE: sends N sonar requests on FD, appends the N readings to FILE.
readings() {
  local fd=$1 n=$2 file=$3 i
  for ((i = 0; i < n; i++)); do printf 'sonar-request!\n' >&"$fd"; done
  for ((i = 0; i < n; i++)); do
    read_reply "$fd" || { echo "no reply to sonar request $i"; return 1; }
    [[ $REPLY =~ ^\(sonar-response!\ ([0-9.e+-]+)\)$ ]] || { echo "bad reply: $REPLY"; return 1; }
    echo "${BASH_REMATCH[1]}" >>"$file"
  done
}

# within FILE CENTER SD: every reading within 5 sd of CENTER, and their mean
# within 4 standard errors of it.
within() {
  awk -v c="$2" -v sd="$3" '
    { n++; s += $1; d = $1 - c; if (d < 0) d = -d; if (d > 5 * sd) bad++ }
    END { m = s / n - c; if (m < 0) m = -m; exit !(n > 0 && !bad && m < 4 * sd / sqrt(n)) }' "$1"
}

start_server sonar "$SERVER" 0 --seed 7 --delay 0 || exit 1
check "the log names the start, the action time and the seed" \
  grep -q 'robot 7.26 from the wall; each action takes 0.0 s; noise seed 7' "$TMP/sonar.log"
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
readings 3 20 "$TMP/r1"
check "20 readings at the start are within the noise of 7.26 (sd 0.0726)" within "$TMP/r1" 7.26 0.0726

printf '(move! 2.26)\n' >&3
readings 3 20 "$TMP/r2"
wait_log sonar 'now [0-9.]+ from the wall'
true_d=$(sed -n 's/.*(move! 2.26): moved [0-9.e+-]*, now \([0-9.e+-]*\) from the wall.*/\1/p' "$TMP/sonar.log")
check "a move changes the distance by about 2.26 (sd 0.226)" \
  awk -v d="$true_d" 'BEGIN { x = 7.26 - d - 2.26; if (x < 0) x = -x; exit !(x < 5 * 0.226) }'
sd=$(awk -v d="$true_d" 'BEGIN { s = d / 100; if (s < 0.01) s = 0.01; print s }')
check "the readings after the move are within the noise of the new distance $true_d" within "$TMP/r2" "$true_d" "$sd"
check "... and far from the old one" awk '{ s += $1 } END { exit !(7.26 - s / NR > 1) }' "$TMP/r2"

printf '(move! -1)\n' >&3
wait_log sonar '\(move! -1\): moved -'
check "a negative move goes away from the wall" [ $? = 0 ]

# Garbage is logged and ignored: the next answer is the next reading.
printf '(unbalanced\n42\n(fly!)\n(move! far)\n' >&3
{ head -c 1048576 /dev/zero | tr '\0' 'x'; printf '\n'; } >&3
readings 3 1 "$TMP/r3"
check "after garbage, a sonar request is still answered" [ "$(wc -l <"$TMP/r3")" = 1 ]
check "an unbalanced line is logged" grep -q 'malformed line: "(unbalanced": column 1: unbalanced parentheses' "$TMP/sonar.log"
check "42 is logged" grep -q 'malformed line: "42": column 1: 42 is not an action' "$TMP/sonar.log"
check "an unknown action is logged" grep -q 'ignoring unknown action (fly!)' "$TMP/sonar.log"
check "a bad move is logged" grep -q 'ignoring (move! far): move! takes one finite number' "$TMP/sonar.log"
check "a megabyte line is logged" grep -q 'a line of 1048576 bytes is longer than the limit' "$TMP/sonar.log"

# A second client is refused while the first is served: told why, then closed.
exec 4<>"/dev/tcp/127.0.0.1/$PORT"
IFS= read -r -t 10 -u 4 line
check "a second client is told it is refused" grep -qE '^\(refused "already serving client 1 ' <<<"$line"
IFS= read -r -t 10 -u 4 line; status=$?
check "... and closed at once" [ "$status" = 1 ]
exec 4<&-

# The robot stays where it is from one session to the next.
exec 3<&-
wait_log sonar 'client 1: 41 sonar requests, 2 moves; final distance'
check "finalize reports the session" [ $? = 0 ]
final=$(sed -n 's/.*client 1: .* final distance \([0-9.e+-]*\)$/\1/p' "$TMP/sonar.log")
wait_log sonar 'client 1 .* is gone'
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
wait_log sonar 'client 2: the robot is'
check "the next session finds the robot where the last one left it ($final)" \
  grep -qF "client 2: the robot is $final from the wall" "$TMP/sonar.log"
exec 3<&-

# The same seed gives the same readings; another seed, others.
start_server again "$SERVER" 0 --seed 7 --delay 0 || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
readings 3 20 "$TMP/again"
exec 3<&-
check "the same seed gives the same readings" diff "$TMP/r1" "$TMP/again"
start_server other "$SERVER" 0 --seed 8 --delay 0 || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
readings 3 20 "$TMP/other"
exec 3<&-
differ() { ! cmp -s "$1" "$2"; }
check "another seed gives other readings" differ "$TMP/r1" "$TMP/other"

# --start and --delay; the answer comes after the action's time (not timed here).
start_server slow "$SERVER" 0 --seed 1 --start 3 --delay 0.1 --once || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
readings 3 3 "$TMP/slow"
check "--start 3: readings within the noise of 3 (sd 0.03)" within "$TMP/slow" 3 0.03
exec 3<&-
wait_exit "$PID"
check "--once: exit 0 when the client leaves" [ "$STATUS" = 0 ]

# The port is taken.
start_server holder "$SERVER" 0 --delay 0 --quiet || exit 1
check "--quiet still names the port, and nothing else" [ "$(wc -l <"$TMP/holder.log")" = 1 ]
"$SERVER" "$PORT" >"$TMP/out" 2>"$TMP/err" &
pid=$!; PIDS+=("$pid")
wait_exit "$pid"
check "a taken port: exit status 1" [ "$STATUS" = 1 ]
check "... with a clear message" grep -q "cannot listen on 127.0.0.1:$PORT: the port is already taken" "$TMP/err"

# Bad command lines.
"$SERVER" --seed -1 2>"$TMP/err"; status=$?
check "--seed -1 is a usage error" [ "$status" = 2 ]
check "... saying what a seed is" grep -q -- '--seed must be a non-negative integer' "$TMP/err"
"$SERVER" --start far 2>"$TMP/err"; status=$?
check "--start far is a usage error" [ "$status" = 2 ]
"$SERVER" 1 2 2>"$TMP/err"; status=$?
check "two ports are a usage error" [ "$status" = 2 ]
finish
