# lib.sh — shared helpers of the online end-to-end tests (sourced).
# ERGO is the interpreter under test; every run is bounded by `timeout`.
set -u
ERGO=$1
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
TMP=$(mktemp -d "${TMPDIR:-/tmp}/ergo-online.XXXXXX")
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$TMP"' EXIT
failures=0

# a TCP port of 127.0.0.1 that was free a moment ago
free_port() {
  "$ERGO" -e '(let ((l (tcp-listen 0 4 #t "127.0.0.1"))) (let-values (((a p b q) (tcp-addresses l #t))) (tcp-close l) (display p)))'
}

# wait (up to 10 s) until something listens on 127.0.0.1:$1
wait_listening() {
  local hex f sl loc rem st rest i
  printf -v hex '%04X' "$1"
  for ((i = 0; i < 500; i++)); do
    for f in /proc/net/tcp /proc/net/tcp6; do
      while read -r sl loc rem st rest; do
        [[ $loc == *:"$hex" && $st == 0A ]] && return 0
      done < "$f"
    done
    sleep 0.02
  done
  return 1
}

check() {  # check NAME CONDITION-STATUS [DETAIL]
  if [ "$2" -eq 0 ]; then echo "ok   $1"; else echo "FAIL $1 ${3-}"; failures=$((failures + 1)); fi
}

finish() { [ $failures -eq 0 ] || { echo "$failures failed"; exit 1; }; echo "all passed"; }
