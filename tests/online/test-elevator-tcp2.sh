#!/bin/bash
# test-elevator-tcp2.sh — Figure 6.6 end to end: the reactive elevator is a TCP client of
# an action server that answers ok; exogenous actions are typed on standard input.
source "$(dirname "$0")/lib.sh"
port=$(free_port)
timeout 30 "$ERGO" -f "$HERE/ack-server.scm" -m "$port" > "$TMP/server" 2> "$TMP/server-err" &
server=$!
wait_listening "$port"; check "action server listens" $?
{ echo '(turnon! 8)'; sleep 3; echo 'stop!'; sleep 2; } |
  timeout 30 "$ERGO" -f "$ROOT/examples/reactive-elevator.scm" -m tcp2 "$port" > "$TMP/out" 2> "$TMP/err"
rc=$?
wait $server
check "exit status 0" $rc "(status $rc)"
expected="down! down! down! down! turnoff! up! up! up! up! up! turnoff! down! down! down! turnoff! down! down! down! down! client closed the connection"
actual=$(tr '\n' ' ' < "$TMP/server" | sed 's/ $//')
[ "$actual" = "$expected" ]; check "the server received the book's actions" $? "got: $actual"
grep -q "<<< Exogenous act: (turnon! 8)" "$TMP/out"; check "read-exogenous echoed (turnon! 8)" $?
grep -q "<<< Exogenous act: stop!" "$TMP/out"; check "read-exogenous echoed stop!" $?
finish
