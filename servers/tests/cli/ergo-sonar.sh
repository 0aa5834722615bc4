#!/bin/bash
# ergo-sonar.sh ERGO SONAR-ROBOT-SERVER SOURCE-DIR [PROGRAM] — end to end: the book's sonar
# robot program (Figure 11.4), unchanged, or PROGRAM (examples/sonar-robot.scm), run online
# by ergo against sonar-robot-server on port 8123, ends close to 5 units from the wall.
# Fails, saying why, when the book's programs are not next to the checkout or port 8123 is taken.
ERGO=$1 SERVER=$2 SRC=$3 PROGRAM=${4:-}
. "$(dirname "$0")/lib.sh"
if [ -z "$PROGRAM" ]; then
  CORPUS=$(corpus_dir "$SRC")
  [ -n "$CORPUS" ] || cannot_run "the book's programs (the conformance corpus) are not there"
  PROGRAM="$CORPUS/book/Examples/sonar-robot.scm"
fi
port_free 8123 || cannot_run "port 8123, which the program uses, is taken by another process"

start_server sonar "$SERVER" 8123 --once --delay 0.1 --seed 11 || exit 1
server=$PID
(cd "$TMP" && timeout 300 "$ERGO" -f "$PROGRAM" -m >"$TMP/ergo.out" 2>"$TMP/ergo.err")
status=$?
check "the program ends normally" [ "$status" = 0 ]
check "ergo starts and stops its interface monitors" \
  bash -c "grep -q 'Starting monitors for 1 exogenous and 1 endogenous interfaces.' '$TMP/ergo.err' &&
           grep -q 'Stopping all interface monitors.' '$TMP/ergo.err'"
wait_exit "$server"
check "the server ends with the session (--once)" [ "$STATUS" = 0 ]
summary=$(grep -E 'client 1: [0-9]+ sonar requests?, [0-9]+ moves?; final distance' "$TMP/sonar.log")
echo "server: ${summary#*: }"
read -r sonars moves final < <(sed -E 's/.*client 1: ([0-9]+) sonar requests?, ([0-9]+) moves?; final distance (.*)$/\1 \2 \3/' <<<"$summary")
check "the program asked for sonar readings ($sonars)" [ "${sonars:-0}" -ge 5 ]
check "the program moved the robot ($moves moves)" [ "${moves:-0}" -ge 1 ]
# The program stops when it believes, within 0.05, that the robot is 5 from the
# wall; its belief rests on readings with an error of about 0.05/sqrt(n), so the
# true distance is within 0.1 of 5 far beyond any run-to-run chance.
check "the robot really ends close to 5 from the wall (final distance $final)" \
  awk -v d="${final:-0}" 'BEGIN { x = d - 5; if (x < 0) x = -x; exit !(x < 0.1) }'
check "no warnings in the server's log (every action was well formed)" \
  bash -c "! grep -q 'warning' '$TMP/sonar.log'"
if [ "$FAILS" -gt 0 ]; then echo "--- ergo's stderr"; tail -20 "$TMP/ergo.err"; echo "--- the server's log"; tail -20 "$TMP/sonar.log"; fi
finish
