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

# start_server NAME COMMAND...: runs the command in the background with its
# stderr in $TMP/NAME.log and stdout in $TMP/NAME.out, waits until it logs
# "listening on HOST:PORT", and sets PORT and PID.
start_server() {
  local name=$1; shift
  "$@" >"$TMP/$name.out" 2>"$TMP/$name.log" &
  PID=$!
  PIDS+=("$PID")
  local i
  for ((i = 0; i < 500; i++)); do
    if grep -q 'listening on' "$TMP/$name.log"; then
      PORT=$(sed -n 's/.*listening on [0-9.]*:\([0-9]*\)$/\1/p' "$TMP/$name.log" | head -1)
      return 0
    fi
    kill -0 "$PID" 2>/dev/null || break
    sleep 0.02
  done
  echo "server $name did not start:"; cat "$TMP/$name.log"
  return 1
}

# wait_log NAME REGEX: waits until the server's log has a line matching REGEX.
wait_log() {
  local i
  for ((i = 0; i < 500; i++)); do
    grep -q -E "$2" "$TMP/$1.log" && return 0
    sleep 0.02
  done
  echo "no line matching '$2' in the log of $1:"; cat "$TMP/$1.log"
  return 1
}

# wait_exit PID: waits for a background process to end (at most 10 s); sets STATUS.
wait_exit() {
  local i
  for ((i = 0; i < 500; i++)); do
    if ! kill -0 "$1" 2>/dev/null; then
      wait "$1"; STATUS=$?
      return 0
    fi
    sleep 0.02
  done
  STATUS=timeout
  return 1
}

# read_reply FD: reads one line from the descriptor into REPLY (10 s at most);
# fails on end of file or time-out.
read_reply() {
  REPLY=
  IFS= read -r -t 10 -u "$1" REPLY
}

# corpus_dir SOURCE-DIR: where the book's programs are (the conformance corpus
# next to the checkout, or $ERGO_CONFORMANCE); prints nothing when absent.
corpus_dir() {
  local c=${ERGO_CONFORMANCE:-$1/../shared/conformance}
  [ -d "$c/book/Examples" ] && (cd "$c" && pwd)
}

# skip MESSAGE: ends the test as skipped (ctest SKIP_RETURN_CODE 77).
skip() { echo "skipped: $1"; exit 77; }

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
