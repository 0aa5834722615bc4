#!/bin/bash
# test-elevator-tcp1.sh — Figure 6.5 end to end: the reactive elevator is a TCP server
# for exogenous actions; a client types smoke!, reset!, (turnon! 8), heat! x3, stop!.
source "$(dirname "$0")/lib.sh"
port=$(free_port)
timeout 30 "$ERGO" -f "$ROOT/examples/reactive-elevator.scm" -m tcp1 "$port" > "$TMP/out" 2> "$TMP/err" &
ergo=$!
wait_listening "$port"; check "server listens" $?
{
  exec 3<>"/dev/tcp/127.0.0.1/$port"
  send() { printf '%s\n' "$1" >&3; sleep "$2"; }
  send 'smoke!' 0.8
  send 'reset!' 0.5
  send '(turnon! 8)' 2.5
  send 'heat!' 0.2; send 'heat!' 0.2; send 'heat!' 0.8
  send 'stop!' 0
  cat <&3 > "$TMP/client"
} &
wait $ergo; rc=$?
wait
check "exit status 0" $rc "(status $rc)"
grep -q "Stopping all interface monitors." "$TMP/err"; check "monitors stopped" $?
grep -q "^Ready to receive exogenous actions!" "$TMP/client"; check "client greeted" $?
# the reactions, read off the actions the elevator performed
awk '
  BEGIN { floor = 7; state = "before" }
  $0 == "ring!" { rings++; if (state == "after") broken = 1; state = "ringing"; next }
  { if (state == "ringing") state = "after" }
  $0 == "up!" { floor++ } $0 == "down!" { floor-- }
  $0 == "turnoff!" { off[floor] = 1 }
  $0 == "toggle-fan!" { fans++ }
  END {
    printf "rings=%d contiguous=%d off8=%d off3=%d off5=%d fans=%d floor=%d\n", rings, !broken, off[8], off[3], off[5], fans, floor
  }' "$TMP/out" > "$TMP/summary"
cat "$TMP/summary"
grep -Eq "rings=[1-9][0-9]* contiguous=1" "$TMP/summary"; check "smoke!: rings until reset!" $?
grep -q "off8=1" "$TMP/summary"; check "(turnon! 8): serves floor 8" $?
grep -q "off3=1 off5=1" "$TMP/summary"; check "floors 3 and 5 served" $?
grep -q "fans=1" "$TMP/summary"; check "heat! x3: the fan is turned on" $?
grep -q "floor=1$" "$TMP/summary"; check "parks on floor 1" $?
finish
