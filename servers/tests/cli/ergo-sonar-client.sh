#!/bin/bash
# ergo-sonar-client.sh ERGO SONAR-ROBOT-SERVER — a Scheme client run by ergo
# (tcp-connect, displayln, read) talks to sonar-robot-server: the two sides read
# each other's data.
ERGO=$1 SERVER=$2
. "$(dirname "$0")/lib.sh"
start_server sonar "$SERVER" 0 --seed 5 --delay 0 --once || exit 1
timeout 60 "$ERGO" -f "$(dirname "$0")/sonar-client.scm" -m "$PORT" >"$TMP/out" 2>"$TMP/err"
check "the Scheme client ends normally" [ "$?" = 0 ]
printf '%s\n' "reply is a list: #t" "reading is an inexact real: #t" "readings near 7.26: #t" \
  "moved about 2.26: #t" >"$TMP/want"
check "it reads the server's answers and the server follows its move" diff "$TMP/want" "$TMP/out"
wait_exit "$PID"
check "the server sees the client close and ends (--once)" [ "$STATUS" = 0 ]
check "the server logged 21 sonar requests and 1 move" grep -q 'client 1: 21 sonar requests, 1 move;' "$TMP/sonar.log"
[ "$FAILS" -gt 0 ] && { cat "$TMP/err"; cat "$TMP/sonar.log" | tail -5; }
finish
