#!/bin/bash
# generic-action-server.sh SERVER — the generic action server over real loopback sockets:
# acknowledgements, malformed and overlong lines, a second client, a client
# that drops, an idle client timed out, the port already taken, --once, and stopping on SIGTERM.
SERVER=$1
. "$(dirname "$0")/lib.sh"

start_server gas "$SERVER" 0 --print || exit 1
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
printf '(up 3)\nsonar-request!\n\n; a comment\n(turnon! 8)\n' >&3
read_reply 3; check "(up 3) is acknowledged with ok" [ "$REPLY" = ok ]
read_reply 3; check "sonar-request! is acknowledged" [ "$REPLY" = ok ]
read_reply 3; check "blank and comment lines are not answered; (turnon! 8) is" [ "$REPLY" = ok ]

printf '(unbalanced\n' >&3
read_reply 3
check "a malformed line is answered with an error datum" \
  [ "$REPLY" = '(error "\"(unbalanced\": column 1: unbalanced parentheses: the list opened here is never closed")' ]
printf '42\n' >&3
read_reply 3
check "42 is not an action" grep -q '42 is not an action' <<<"$REPLY"

{ head -c 1048576 /dev/zero | tr '\0' 'x'; printf '\n(down 2)\n'; } >&3
read_reply 3
check "a megabyte line is refused" grep -q 'a line of 1048576 bytes is longer than the limit of 65536' <<<"$REPLY"
read_reply 3
check "... and the next line is served" [ "$REPLY" = ok ]
check "the log shows the actions" grep -q 'client 1: (turnon! 8) -> ok' "$TMP/gas.log"
check "--print lists them on stdout" diff <(printf '%s\n' '(up 3)' 'sonar-request!' '(turnon! 8)' '(down 2)') "$TMP/gas.out"

# A second client while the first is served: told why and closed at once, the first goes on.
exec 4<>"/dev/tcp/127.0.0.1/$PORT"
IFS= read -r -t 10 -u 4 line
check "a second client is told it is refused, as a datum" \
  grep -qE '^\(refused "already serving client 1 \(127\.0\.0\.1:[0-9]+\)"\)$' <<<"$line"
IFS= read -r -t 10 -u 4 line; status=$?
check "... then closed (end of file, not a time-out)" [ "$status" = 1 ]
wait_log gas 'refusing a connection from 127.0.0.1:[0-9]+: already serving client 1'
check "... and the log says why" [ $? = 0 ]
exec 4<&-
printf '(up 4)\n' >&3
read_reply 3; check "the first client is still served" [ "$REPLY" = ok ]

# The first client drops without a word; the next one is served.
exec 3<&-
wait_log gas 'client 1 \(127.0.0.1:[0-9]+\) is gone: the client closed the connection'
check "the log says the client left" [ $? = 0 ]
check "finalize ran for it" grep -q 'client 1: session ended after 5 actions' "$TMP/gas.log"
exec 3<>"/dev/tcp/127.0.0.1/$PORT"
printf 'again!\n' >&3
read_reply 3; check "a new client is served after the first left" [ "$REPLY" = ok ]
check "it is client 2" grep -q 'client 2 connected from' "$TMP/gas.log"

# A client that sends a line and vanishes before the (delayed) answer.
start_server slow "$SERVER" 0 --delay 0.2 || exit 1
exec 5<>"/dev/tcp/127.0.0.1/$PORT"
printf '(move! 1)\n' >&5
exec 5<&-
wait_log slow 'client 1 .* is gone'
check "a client dropping before its answer ends its session" [ $? = 0 ]
exec 5<>"/dev/tcp/127.0.0.1/$PORT"
printf '(move! 2)\n' >&5
read_reply 5; check "... and the server goes on serving" [ "$REPLY" = ok ]
exec 5<&-

# --idle-timeout: a silent client is told so, then closed; a busy one is not.
start_server idle "$SERVER" 0 --idle-timeout 0.5 || exit 1
exec 5<>"/dev/tcp/127.0.0.1/$PORT"
printf 'a!\n' >&5; read_reply 5; check "--idle-timeout: a line in time is served" [ "$REPLY" = ok ]
sleep 0.3
printf 'b!\n' >&5; read_reply 5; check "... and the time starts again with each line" [ "$REPLY" = ok ]
IFS= read -r -t 5 -u 5 line
check "a client silent for 0.5 s is told why" [ "$line" = '(timeout "no line from the client for 0.5 s")' ]
IFS= read -r -t 5 -u 5 line; status=$?
check "... then closed" [ "$status" = 1 ]
wait_log idle 'client 1 .* is gone: timed out: no line from the client for 0.5 s'
check "... and the log says so" [ $? = 0 ]
exec 5<&-
exec 5<>"/dev/tcp/127.0.0.1/$PORT"
printf 'c!\n' >&5; read_reply 5; check "... and the next client is served" [ "$REPLY" = ok ]
exec 5<&-
"$SERVER" 0 --idle-timeout soon 2>"$TMP/err"; status=$?
check "a bad --idle-timeout is a usage error" [ "$status" = 2 ]

# The port is taken: a clear message, exit status 1, no hang.
taken=$PORT
"$SERVER" "$taken" >"$TMP/out" 2>"$TMP/err" &
pid=$!; PIDS+=("$pid")
wait_exit "$pid"
check "a taken port: exit status 1" [ "$STATUS" = 1 ]
check "... and the message says so" grep -q "error: cannot listen on 127.0.0.1:$taken: the port is already taken" "$TMP/err"

# Bad command lines.
"$SERVER" 70000 2>"$TMP/err"; status=$?
check "port 70000 is a usage error (status 2)" [ "$status" = 2 ]
check "... saying the range" grep -q 'PORT must be between 0 and 65535, not 70000' "$TMP/err"
"$SERVER" --delay soon 2>"$TMP/err"; status=$?
check "a bad --delay is a usage error" [ "$status" = 2 ]
"$SERVER" 0 --host not-an-address 2>"$TMP/err"; status=$?
check "a bad --host is refused" [ "$status" = 1 ]
check "... as not an address" grep -q "not an IP address" "$TMP/err"
"$SERVER" --reply '(a' 2>"$TMP/err"; status=$?
check "a bad --reply is a usage error" [ "$status" = 2 ]

# --once: the server ends with its first session.
start_server once "$SERVER" 0 --once --reply done || exit 1
exec 6<>"/dev/tcp/127.0.0.1/$PORT"
printf 'x!\n' >&6
read_reply 6; check "--reply changes the answer" [ "$REPLY" = done ]
exec 6<&-
wait_exit "$PID"
check "--once: the server exits 0 after the client leaves" [ "$STATUS" = 0 ]

# SIGTERM stops a server with a client connected.
start_server term "$SERVER" 0 || exit 1
exec 7<>"/dev/tcp/127.0.0.1/$PORT"
wait_log term 'client 1 connected'
kill -TERM "$PID"
wait_exit "$PID"
check "SIGTERM: exit 0" [ "$STATUS" = 0 ]
check "... with the client's session finalized" grep -q 'session ended after 0 actions' "$TMP/term.log"
IFS= read -r -t 10 -u 7 line; status=$?
check "... and the client sees the end of the connection" [ "$status" = 1 ]
exec 7<&-
finish
