#!/bin/sh
# coverage.sh — the whole ctest suite's line coverage per layer (the folders of src/), with gcovr.
#
#   tests/coverage.sh            configure and build build-cov (ERGO_COVERAGE=ON, Debug),
#                                clear old counters, run ctest there, print the table
#   tests/coverage.sh --report   print the table from the counters already in build-cov
#
# BUILD=dir picks another build directory; CTEST_ARGS="-R regex" runs a subset.
# ctest opens TCP ports: on a shared machine run this in a private network namespace.
# The table: one row per folder of src/, lines covered / lines with code, and
# the total; build-cov/coverage.json keeps gcovr's per-file summary and
# build-cov/coverage/index.html the annotated sources.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build-cov}
report_only=no
[ "${1:-}" = --report ] && report_only=yes

if [ $report_only = no ]; then
  launcher=""
  command -v ccache >/dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
  cmake -S "$root" -B "$build" -DERGO_COVERAGE=ON -DCMAKE_BUILD_TYPE=Debug $launcher >/dev/null
  cmake --build "$build" -j2
  find "$build" -name '*.gcda' -delete
  # The table is printed even when a test fails; the status says so.
  ctest_status=0
  # shellcheck disable=SC2086
  ctest --test-dir "$build" -j2 --output-on-failure ${CTEST_ARGS:-} || ctest_status=$?
fi

mkdir -p "$build/coverage"
gcovr -r "$root" --object-directory "$build" --filter "$root/src/" -j2 \
      --json-summary "$build/coverage.json" --html-details "$build/coverage/index.html" >/dev/null

/usr/bin/python3 - "$build/coverage.json" <<'EOF'
import json, sys
layers = ["core", "data", "read", "print", "runtime", "front", "vm", "jit",
          "ergo", "online", "api", "app"]
files = json.load(open(sys.argv[1]))["files"]
covered, total = {}, {}
for f in files:
    parts = f["filename"].split("/")
    if len(parts) < 3 or parts[0] != "src":
        continue
    layer = parts[1]
    covered[layer] = covered.get(layer, 0) + f["line_covered"]
    total[layer] = total.get(layer, 0) + f["line_total"]
print("| layer | lines covered | lines | coverage |")
print("|---|---:|---:|---:|")
for layer in layers + sorted(set(total) - set(layers)):
    if total.get(layer):
        print(f"| {layer} | {covered[layer]} | {total[layer]} | {100.0 * covered[layer] / total[layer]:.1f}% |")
c, t = sum(covered.values()), sum(total.values())
print(f"| all of src/ | {c} | {t} | {100.0 * c / t:.1f}% |")
EOF

if [ $report_only = no ] && [ "$ctest_status" -ne 0 ]; then
  echo "coverage.sh: ctest failed (status $ctest_status); the table counts the runs that completed" >&2
  exit "$ctest_status"
fi
