#!/bin/bash
# unity-scripts.sh SOURCE-DIR — the CarChase Unity scripts compile with Mono's C# compiler
# against the UnityEngine stand-in (warnings are errors), and their tests pass under mono:
# the ErgoServer's framing, commands, reports and faults over loopback, the protocol cases
# that carchase-server passes too (protocol-cases.txt), and the scripts' frames, triggers
# and keys.
SRC=$1
UNITY="$SRC/projects/carchase/unity"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
set -e
command -v mcs >/dev/null || { echo "mcs is missing (Debian's mono-mcs: tests/setup.sh installs it)"; exit 1; }
command -v mono >/dev/null || { echo "mono is missing (Debian's mono-runtime: tests/setup.sh installs it)"; exit 1; }
# The scripts alone, as Unity compiles them (against the stand-in here).
mcs -nologo -warnaserror -target:library -out:"$TMP/scripts.dll" \
  "$UNITY"/Assets/*.cs "$UNITY/tests/UnityEngineStandIn.cs"
echo "ok - the scripts compile"
# With the tests.
mcs -nologo -warnaserror -out:"$TMP/tests.exe" "$UNITY"/Assets/*.cs "$UNITY"/tests/*.cs
CARCHASE_PROTOCOL_CASES="$SRC/tests/carchase/protocol-cases.txt" timeout 120 mono "$TMP/tests.exe"
