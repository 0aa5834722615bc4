#!/bin/bash
# unity-driver.sh SOURCE-DIR ERGO — the book's u3d-car.scm, run by `play.sh --unity`, drives
# the Unity scripts themselves: JoyRideCar, LookAheadScript and their ErgoServer, compiled
# with Mono against the UnityEngine stand-in and run headless at 60 frames a second by
# tests/host/SceneHost.cs on the book's port 8123. The car goes, turns when a rock is
# reported 30 ahead, goes straight when it is gone; the game quits and the driver ends.
SRC=$1
export ERGO=$2
UNITY="$SRC/projects/carchase/unity"
. "$SRC/servers/tests/cli/lib.sh"
port_free 8123 || { echo "port 8123, which the driver uses, is taken by another process"; exit 1; }
command -v mcs >/dev/null || { echo "mcs is missing (Debian's mono-mcs: tests/setup.sh installs it)"; exit 1; }

mcs -nologo -warnaserror -main:SceneHost -out:"$TMP/host.exe" "$UNITY"/Assets/*.cs \
  "$UNITY/tests/UnityEngineStandIn.cs" "$UNITY/tests/TestRunner.cs" "$UNITY/tests/host/SceneHost.cs"
check "the scripts and the host compile" test -s "$TMP/host.exe"
start_server unity mono "$TMP/host.exe" 8123 60 || exit 1
timeout 60 "$SRC/projects/carchase/play.sh" --unity --trace >"$TMP/out" 2>"$TMP/err"
status=$?
check "play.sh --unity ends when the game quits, status 0 (got $status)" [ "$status" = 0 ]
check "... the driver saw the game close the connection" grep -q "The game has closed the connection" "$TMP/err"
wait_exit "$PID"
check "the game quits, status 0 (got $STATUS)" [ "$STATUS" = 0 ]
check "the driver's actions and the game's reports, in order" diff - "$TMP/out" <<'TRACE'
Sending go!
Received (object-detect! 30.0)
Sending right-turn!
Received (object-detect! 0)
Sending straight!
TRACE
check "what the JoyRide car did with them" diff - "$TMP/unity.out" <<'CAR'
JoyRide go!: force 35, turn 0
JoyRide right-turn!: force 35, turn 0.6
JoyRide straight!: force 35, turn 0
the game quits
CAR
check "the ErgoServer served one program" grep -q "ErgoServer: a connection from ERGO (program 1)" "$TMP/unity.log"
if [ "$FAILS" -gt 0 ]; then echo "--- driver"; cat "$TMP/out" "$TMP/err"; echo "--- game"; cat "$TMP/unity.out" "$TMP/unity.log"; fi
finish
