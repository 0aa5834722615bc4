#!/bin/bash
# play.sh — one command for a game of CarChase: an ERGO driver against the headless game or Unity.
#
#   projects/carchase/play.sh [--driver book|evasive] [--unity] [--trace] [GAME-OPTION...]
#
# Without --unity, starts build/servers/carchase-server on port 8123 with the
# GAME-OPTIONs (in the terminal view when run in a terminal: see
# `carchase-server --help`), connects the driver to it and ends when the game
# ends, with the game's result line. With --unity, connects the driver to the
# Unity game, which must be running already. --driver book (the default) is
# the book's u3d-car.scm; evasive is evasive-car.scm. --trace shows the
# actions sent and received (not over the terminal view, which the driver's
# output would garble). ERGO and CARCHASE_SERVER name the programs when they
# are not in build/ beside projects/.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
ERGO=${ERGO:-$root/build/ergo}
SERVER=${CARCHASE_SERVER:-$root/build/servers/carchase-server}
driver=u3d-car.scm unity=0 trace=()
while [ $# -gt 0 ]; do
  case $1 in
    --driver)
      case ${2:-} in
        book) driver=u3d-car.scm ;;
        evasive) driver=evasive-car.scm ;;
        *) echo "play.sh: --driver: expected book or evasive, not '${2:-}'" >&2; exit 2 ;;
      esac
      shift 2 ;;
    --unity) unity=1; shift ;;
    --trace) trace=(trace); shift ;;
    -h|--help) sed -n '2,/^set -u/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) break ;;
  esac
done
[ -x "$ERGO" ] || { echo "play.sh: no ergo at $ERGO (build it, or set ERGO)" >&2; exit 1; }
ERGO=$(cd "$(dirname "$ERGO")" && pwd)/$(basename "$ERGO")   # the driver runs in $here

run_driver() { cd "$here" && "$ERGO" -f "$driver" -m "${trace[@]}"; }

if [ "$unity" = 1 ]; then
  run_driver
  exit
fi
[ -x "$SERVER" ] || { echo "play.sh: no carchase-server at $SERVER (build it, or set CARCHASE_SERVER)" >&2; exit 1; }

# listening PORT: something listens on 127.0.0.1:PORT (without connecting to it).
listening() {
  local hex sl loc rem st rest
  printf -v hex '%04X' "$1"
  while read -r sl loc rem st rest; do
    [[ $loc == 0100007F:"$hex" && $st == 0A ]] && return 0
  done </proc/net/tcp
  return 1
}
if listening 8123; then
  echo "play.sh: port 8123 is taken (is another game running?)" >&2
  exit 1
fi

# The game keeps standard input (its keyboard, in a terminal); the driver
# connects as soon as the game listens and ends when the game closes. If the
# driver fails first, the game is stopped.
"$SERVER" 8123 "$@" <&0 &
game=$!
(
  for _ in $(seq 200); do listening 8123 && break; kill -0 "$game" 2>/dev/null || exit 0; sleep 0.05; done
  if [ -t 1 ] && [ -t 0 ]; then run_driver >/dev/null 2>&1; else run_driver; fi
) </dev/null &
driver=$!
wait -n "$game" "$driver"
if kill -0 "$game" 2>/dev/null; then
  wait "$driver"
  status=$?
  if [ "$status" != 0 ]; then
    echo "play.sh: the driver ended with status $status; stopping the game" >&2
    kill -TERM "$game"
  fi
fi
wait "$game"
status=$?
wait "$driver" 2>/dev/null
exit $status
