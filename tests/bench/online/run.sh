#!/bin/bash
# run.sh — online latency: exogenous action arriving on a socket -> first endogenous
# action it triggers reaching the peer, over loopback.
# Usage: tests/bench/online/run.sh build/ergo [ROUNDS] [PAUSE]
set -u
ergo=$1
rounds=${2:-1000}
pause=${3:-0.12}
here=$(cd "$(dirname "$0")" && pwd)
port=$("$ergo" -e '(let ((l (tcp-listen 0 4 #t "127.0.0.1"))) (let-values (((a p b q) (tcp-addresses l #t))) (tcp-close l) (display p)))')
"$ergo" -f "$here/echo-robot.scm" -m "$port" 2>/dev/null &
robot=$!
printf -v hex '%04X' "$port"
for ((i = 0; i < 500; i++)); do   # until the robot listens
  grep -q ":$hex [0-9A-F:]* 0A" /proc/net/tcp /proc/net/tcp6 2>/dev/null && break
  sleep 0.02
done
"$ergo" -f "$here/latency-client.scm" -m "$port" "$rounds" "$pause"
wait $robot
