# lib.sh SOURCE-DIR ERGO CARCHASE-SERVER — sourced by the CarChase project's tests: the
# servers' test helpers, and one game played through the project's play.sh.
SRC=$1
export ERGO=$2 CARCHASE_SERVER=$3
. "$SRC/servers/tests/cli/lib.sh"
port_free 8123 || { echo "port 8123, which the drivers use, is taken by another process"; exit 1; }

# play DRIVER SEED TIME-LIMIT: one game of DRIVER (book, evasive) against the
# scripted chaser at 4 times real time, the actions traced; stdout in
# $TMP/out, stderr (the game's log and ergo's) in $TMP/err, and the game's
# commands and reports, "7.42 s: JoyRide right-turn!", in $TMP/events.
play() {
  timeout 60 "$SRC/projects/carchase/play.sh" --driver "$1" --trace --view lines --patrol chaser \
    --seed "$2" --speed 4 --time-limit "$3" >"$TMP/out" 2>"$TMP/err"
  local status=$?
  check "play.sh ends with the game, status 0 (got $status)" [ "$status" = 0 ]
  grep -E 'carchase-server: [0-9.]+ s: (look-ahead|JoyRide) ' "$TMP/err" | grep -v 'JoyRide at' |
    sed 's/^carchase-server: //' >"$TMP/events"
}
