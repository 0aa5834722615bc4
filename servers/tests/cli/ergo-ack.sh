#!/bin/bash
# ergo-ack.sh ERGO GENERIC-ACTION-SERVER SOURCE-DIR — end to end: the book's reactive
# elevator as a TCP client of an action server that answers ok (Figure 6.6), run
# unchanged against generic-action-server on port 8123, with (turnon! 8) typed as an
# exogenous action. The server receives the actions the book's run produces (the
# conformance corpus's record of it). Fails, saying why, when the book's
# programs are not next to the checkout or port 8123 is taken.
ERGO=$1 SERVER=$2 SRC=$3
. "$(dirname "$0")/lib.sh"
CORPUS=$(corpus_dir "$SRC")
[ -n "$CORPUS" ] || cannot_run "the book's programs (the conformance corpus) are not there"
port_free 8123 || cannot_run "port 8123, which the program uses, is taken by another process"

start_server ack "$SERVER" 8123 --once --print || exit 1
server=$PID
# Standard input: the exogenous action, then held open (no end of file) until
# ergo is done, as an online reader must not see the end of its input.
mkfifo "$TMP/stdin"
trap "" PIPE   # if ergo dies early, writing its input must not kill this script
(cd "$CORPUS/book/Examples" && timeout 120 "$ERGO" -f reactive-elevator-tcp2.scm -m \
   <"$TMP/stdin" >"$TMP/ergo.out" 2>"$TMP/ergo.err") &
ergo=$!
exec 3>"$TMP/stdin"
printf '(turnon! 8)\n' >&3
wait "$ergo"; status=$?
exec 3>&-
check "the program ends normally" [ "$status" = 0 ]
check "it read the exogenous action" grep -q '<<< Exogenous act: (turnon! 8)' "$TMP/ergo.out"
wait_exit "$server"
check "the server ends with the session (--once)" [ "$STATUS" = 0 ]
want="$CORPUS/cases/ch6-tcp2-main.helper.out"
check "the server received the book's actions, in order" \
  diff <(grep -v 'client closed the connection' "$want") "$TMP/ack.out"
check "and acknowledged each one" \
  [ "$(grep -c -- '-> ok' "$TMP/ack.log")" = "$(wc -l <"$TMP/ack.out")" ]
if [ "$FAILS" -gt 0 ]; then echo "--- ergo's stderr"; tail -20 "$TMP/ergo.err"; echo "--- the server's log"; tail -20 "$TMP/ack.log"; fi
finish
