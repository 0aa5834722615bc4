#!/bin/bash
# run.sh — online reaction time over loopback: an exogenous (ping! k) arriving on a
# socket -> the endogenous (pong! k) it triggers reaching the peer, back to back, with
# the output interface's rest off and at the book's 0.1 s; and the rate at which a run
# absorbs a flood of exogenous actions. Prints a markdown table.
# Usage: tests/bench/online/run.sh build/ergo [ROUNDS] [FLOOD]
set -u
ergo=$1
rounds=${2:-2000}
flood=${3:-20000}
here=$(cd "$(dirname "$0")" && pwd)

one_run() {  # one_run REST ROUNDS FLOOD LABEL
  local port robot hex
  port=$("$ergo" -e '(let ((l (tcp-listen 0 4 #t "127.0.0.1"))) (let-values (((a p b q) (tcp-addresses l #t))) (tcp-close l) (display p)))')
  "$ergo" -f "$here/echo-robot.scm" -m "$port" "$1" 2>/dev/null &
  robot=$!
  printf -v hex '%04X' "$port"
  for ((i = 0; i < 500; i++)); do   # until the robot listens
    grep -q ":$hex [0-9A-F:]* 0A" /proc/net/tcp /proc/net/tcp6 2>/dev/null && break
    sleep 0.02
  done
  "$ergo" -f "$here/latency-client.scm" -m "$port" "$2" 0 "$3" "$4"
  wait $robot
}

echo "| rest of the 'out interface | round trips | round trips a second | median | 99th percentile | max | exogenous actions absorbed a second |"
echo "|---|---:|---:|---:|---:|---:|---:|"
one_run 0 "$rounds" "$flood" "off (\`#:rest 0\`)"
one_run default "$rounds" 0 "the default (a writer to TCP: no rest)"
one_run 0.1 20 0 "0.1 s (\`#:rest 0.1\`, the book's pace)"
