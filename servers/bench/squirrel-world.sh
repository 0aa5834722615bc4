#!/bin/bash
# squirrel-world.sh SERVER ROUNDTRIP [N] — the Squirrel World server's cost, as markdown tables:
# actions per second with four squirrels at full speed (each client sends its next action as
# soon as it has the answer to the last; the actions clock with no pace, so nothing waits for
# the game clock), and the round trip of one action on the real clock. N: actions per client
# (default 20000). A measurement, not a test. Run from anywhere:
#   servers/bench/squirrel-world.sh build/servers/squirrel-world build/servers/servers-roundtrip
SERVER=$1 ROUNDTRIP=$2 N=${3:-20000}
TMP=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; wait 2>/dev/null; rm -rf "$TMP"' EXIT

# serve ARGS...: starts a server on a free port with ARGS; sets PORT and SERVER_PID.
serve() {
  "$SERVER" 0 --view none --quiet --seed 1 "$@" >/dev/null 2>"$TMP/log" &
  SERVER_PID=$!
  for _ in $(seq 200); do grep -q 'listening on' "$TMP/log" && break; sleep 0.01; done
  PORT=$(sed -n 's/.*listening on [0-9.]*:\([0-9]*\)$/\1/p' "$TMP/log")
}
# cpu_ticks PID: the process's user + system cpu time so far, in clock ticks.
cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }
# row LABEL CLIENTS N ACTION: one run of servers-roundtrip, as a table row; the server's
# cpu time per action comes from /proc (so it holds on a busy machine, where elapsed
# times do not).
row() {
  local out c0 c1 hz
  hz=$(getconf CLK_TCK)
  c0=$(cpu_ticks "$SERVER_PID")
  out=$("$ROUNDTRIP" --greeting --clients "$2" "$PORT" "$3" "$4")
  c1=$(cpu_ticks "$SERVER_PID")
  # "... median M us, 99th percentile P us, max X us; R actions/s"
  read -r median p99 rate < <(sed -E 's/.*median ([0-9]+) us, 99th percentile ([0-9]+) us, max [0-9]+ us; ([0-9]+) actions\/s/\1 \2 \3/' <<<"$out")
  cpu=$(awk -v t=$((c1 - c0)) -v hz="$hz" -v n=$(($2 * $3)) 'BEGIN { printf "%.1f", t / hz * 1e6 / n }')
  echo "| $1 | $2 | \`$4\` | $(( $2 * $3 )) | $rate | $cpu | $median | $p99 |"
}
FREE=(--clock actions --pace 0 --energy 1000000000 --time-limit 1000000000)

echo "| clock | squirrels | action | actions | actions/s | server cpu µs/action | median round trip µs | 99th percentile µs |"
echo "|---|---:|---|---:|---:|---:|---:|---:|"
for action in feel look listen forward; do
  serve "${FREE[@]}"; row "actions, pace 0" 4 "$N" "$action"; kill "$SERVER_PID"; wait "$SERVER_PID" 2>/dev/null
done
serve "${FREE[@]}"; row "actions, pace 0" 1 "$N" feel; kill "$SERVER_PID"; wait "$SERVER_PID" 2>/dev/null
serve --speed 100000 --energy 1000000000 --time-limit 1000000000
row "real, speed 100000 (a tick is 0.125 µs)" 1 "$N" feel; kill "$SERVER_PID"; wait "$SERVER_PID" 2>/dev/null
serve --speed 100000 --energy 1000000000 --time-limit 1000000000
row "real, speed 100000" 4 "$N" feel; kill "$SERVER_PID"; wait "$SERVER_PID" 2>/dev/null
serve --speed 1
row "real, speed 1 (a tick is 12.5 ms)" 1 200 feel; kill "$SERVER_PID"; wait "$SERVER_PID" 2>/dev/null
