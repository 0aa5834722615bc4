#!/bin/bash
# test-faults.sh — online runs whose peers misbehave end with a clear message naming the
# interface, and exit without hanging (each run is bounded by timeout; 124 means a hang).
source "$(dirname "$0")/lib.sh"
ELEVATOR="$ROOT/examples/reactive-elevator.scm"

# run_tcp1 NAME CLIENT-COMMAND EXPECTED-MESSAGE-REGEX: the elevator as TCP server,
# a client that misbehaves
run_tcp1() {
  local name=$1 client=$2 expect=$3 port rc
  port=$(free_port)
  timeout 20 "$ERGO" -f "$ELEVATOR" -m tcp1 "$port" > "$TMP/$name.out" 2> "$TMP/$name.err" &
  local ergo=$!
  wait_listening "$port"
  ( exec 3<>"/dev/tcp/127.0.0.1/$port"; eval "$client" ) > /dev/null 2>&1 &
  wait $ergo; rc=$?
  [ $rc -ne 124 ] && [ $rc -lt 128 ]; check "$name: exits (no hang, no crash)" $? "(status $rc)"
  grep -Eq "$expect" "$TMP/$name.err"; check "$name: message" $? "$(tail -3 "$TMP/$name.err")"
  grep -q "'in interface 1" "$TMP/$name.err"; check "$name: names the interface" $?
}

# (a client drains what it was sent before closing, so that it closes cleanly)
drain='timeout 0.5 cat <&3'
run_tcp1 peer-closes 'printf "smoke!\n" >&3; sleep 0.3; eval "$drain"; exec 3>&-' \
  "end of file: the source of exogenous actions has closed"
run_tcp1 unbalanced 'printf "(unbalanced" >&3; sleep 0.3; eval "$drain"; exec 3>&-' \
  "read: expected a .\\). to close .\\(."
run_tcp1 number 'printf "42\n" >&3; sleep 2' "42 is not an action"
run_tcp1 megabyte-line 'head -c 1048576 /dev/zero | tr "\0" a >&3; printf "\n" >&3; sleep 2' \
  "aaaaaaaa[.]{3} is not an action"

# the server port is taken
port=$(free_port)
timeout 20 "$ERGO" -e "(define l (tcp-listen $port 4 #t \"127.0.0.1\"))" -e '(sleep 8)' &
holder=$!
wait_listening "$port"
timeout 20 "$ERGO" -f "$ELEVATOR" -m tcp1 "$port" > "$TMP/taken.out" 2> "$TMP/taken.err"
rc=$?
kill $holder 2>/dev/null
[ $rc -ne 124 ] && [ $rc -lt 128 ]; check "port taken: exits" $? "(status $rc)"
grep -q "tcp-listen: listen failed" "$TMP/taken.err" && grep -q "Address already in use" "$TMP/taken.err"
check "port taken: message" $? "$(cat "$TMP/taken.err")"
grep -q "'in interface 1" "$TMP/taken.err"; check "port taken: names the interface" $?

# nobody listens on the client port
port=$(free_port)
echo '(turnon! 8)' | timeout 20 "$ERGO" -f "$ELEVATOR" -m tcp2 "$port" > "$TMP/refused.out" 2> "$TMP/refused.err"
rc=$?
[ $rc -ne 124 ] && [ $rc -lt 128 ]; check "nobody listens: exits" $? "(status $rc)"
grep -q "tcp-connect: connection failed" "$TMP/refused.err" && grep -q "Connection refused" "$TMP/refused.err"
check "nobody listens: message" $? "$(cat "$TMP/refused.err")"
grep -q "'out interface 1" "$TMP/refused.err"; check "nobody listens: names the interface" $?

# the action server goes away mid-run: the writer's read gets eof, and its error stops the run
port=$(free_port)
timeout 20 "$ERGO" -e "(define ports (open-tcp-server $port \"127.0.0.1\"))" \
  -e '(read (car ports))' -e "(displayln 'ok (cadr ports))" -e '(read (car ports))' > /dev/null 2>&1 &
wait_listening "$port"
{ sleep 5; } | timeout 20 "$ERGO" -f "$ELEVATOR" -m tcp2 "$port" > "$TMP/gone.out" 2> "$TMP/gone.err"
rc=$?
[ $rc -ne 124 ] && [ $rc -lt 128 ]; check "server goes away: exits" $? "(status $rc)"
grep -q "bad read from server" "$TMP/gone.err"; check "server goes away: message" $? "$(cat "$TMP/gone.err")"
grep -q "'out interface 1" "$TMP/gone.err"; check "server goes away: names the interface" $?

# Ctrl-C ends an online run promptly (the elevator waits forever for stop!)
port=$(free_port)
timeout 20 "$ERGO" -f "$ELEVATOR" -m tcp1 "$port" > "$TMP/int.out" 2> "$TMP/int.err" &
ergo=$!
wait_listening "$port"
( exec 3<>"/dev/tcp/127.0.0.1/$port"; sleep 4 ) &
# interrupt once the online run has started its monitors (however loaded the machine)
for _ in $(seq 100); do grep -q "Starting monitors" "$TMP/int.err" && break; sleep 0.1; done
sleep 0.3
kill -INT $ergo
wait $ergo; rc=$?
[ $rc -eq 1 ]; check "Ctrl-C: exits" $? "(status $rc)"
grep -q "user break" "$TMP/int.err"; check "Ctrl-C: user break" $?
grep -q "Stopping all interface monitors." "$TMP/int.err"; check "Ctrl-C: monitors stopped" $?
finish
