# lib.sh — shell helpers for the servers' end-to-end tests (sourced, bash).
# Every wait is bounded, so a broken server fails a test instead of hanging it.

TMP=$(mktemp -d)
PIDS=()
FAILS=0
cleanup() {
  local p
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$TMP"
}
trap cleanup EXIT

pass() { echo "ok - $1"; }
fail() { echo "FAIL - $1"; FAILS=$((FAILS + 1)); }
check() {  # check NAME COMMAND...: passes when the command succeeds
  local name=$1; shift
  if "$@"; then pass "$name"; else fail "$name"; fi
}
finish() {
  if [ "$FAILS" -gt 0 ]; then echo "$FAILS failed"; exit 1; fi
  echo "all passed"
}

# wait_until SECONDS COMMAND...: runs the command every 0.02 s until it
# succeeds (then succeeds) or SECONDS have passed (then fails).
wait_until() {
  local i tries=$(($1 * 50))
  shift
  for ((i = 0; i < tries; i++)); do
    "$@" && return 0
    sleep 0.02
  done
  return 1
}

# gone PID: the process has ended.
gone() { ! kill -0 "$1" 2>/dev/null; }

# listening_or_gone LOG PID: the log says "listening on", or the process has ended.
listening_or_gone() { grep -qs 'listening on' "$1" || gone "$2"; }

# start_server NAME COMMAND...: runs the command in the background with its
# stderr in $TMP/NAME.log and stdout in $TMP/NAME.out, waits (at most 10 s,
# less if it ends) until it logs "listening on HOST:PORT", and sets PORT and PID.
start_server() {
  local name=$1; shift
  "$@" >"$TMP/$name.out" 2>"$TMP/$name.log" &
  PID=$!
  PIDS+=("$PID")
  local log="$TMP/$name.log"
  wait_until 10 listening_or_gone "$log" "$PID"
  if grep -q 'listening on' "$log"; then
    PORT=$(sed -n 's/.*listening on [0-9.]*:\([0-9]*\)$/\1/p' "$log" | head -1)
    return 0
  fi
  echo "server $name did not start:"; cat "$log"
  return 1
}

# wait_log NAME REGEX: waits (at most 10 s) until the server's log has a line matching REGEX.
wait_log() {
  wait_until 10 grep -q -E "$2" "$TMP/$1.log" && return 0
  echo "no line matching '$2' in the log of $1:"; cat "$TMP/$1.log"
  return 1
}

# wait_exit PID: waits for a background process to end (at most 10 s); sets STATUS.
wait_exit() {
  if wait_until 10 gone "$1"; then
    wait "$1"; STATUS=$?
    return 0
  fi
  STATUS=timeout
  return 1
}

# read_reply FD: reads one line from the descriptor into REPLY (10 s at most);
# fails on end of file or time-out.
read_reply() {
  REPLY=
  IFS= read -r -t 10 -u "$1" REPLY
}

# eof_on FD: the game closes the connection: reading it (past any reports)
# comes to the end of the stream within 10 s.
eof_on() {
  local status line
  while :; do
    IFS= read -r -t 10 -u "$1" line
    status=$?
    [ "$status" = 0 ] || break
  done
  [ "$status" = 1 ]
}
# corpus_dir SOURCE-DIR: where the book's programs are (the conformance corpus
# next to the checkout, or $ERGO_CONFORMANCE); prints nothing when absent.
corpus_dir() {
  local c=${ERGO_CONFORMANCE:-$1/../shared/conformance}
  [ -d "$c/book/Examples" ] && (cd "$c" && pwd)
}

# cannot_run MESSAGE: ends the test as failed, saying why it could not run (a
# missing corpus or a taken port is a failure: a skipped test hides a regression).
cannot_run() { echo "FAIL - cannot run: $1"; exit 1; }

# port_free PORT: nothing listens on 127.0.0.1:PORT (read from /proc/net/tcp).
port_free() {
  local hex sl loc rem st rest f
  printf -v hex '%04X' "$1"
  for f in /proc/net/tcp /proc/net/tcp6; do
    [ -r "$f" ] || continue
    while read -r sl loc rem st rest; do
      [[ $loc == *:"$hex" && $st == 0A ]] && return 1
    done <"$f"
  done
  return 0
}
