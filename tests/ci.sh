#!/bin/bash
# ci.sh — what CI runs (.ci/run): the build and its ctest, the suite under ASan+UBSan, the gc-stress job.
#
#   tests/ci.sh                      the three jobs below, in this order
#   tests/ci.sh build sanitize ...   only the jobs named
#
# build      cmake into build/, then the whole ctest suite (but the gc-stress
#            tests, which the third job runs).
# sanitize   cmake into build-asan/ with clang, -DERGO_SANITIZE=address,undefined
#            (cmake/sanitize.cmake: -O1, no recovery, so that a report fails
#            its test) and -DERGO_FUZZ=ON (the libFuzzer targets, whose short
#            runs are tests there), then the whole ctest suite but the tests
#            labelled no-sanitizer (tests/CMakeLists.txt says why each one is).
# gc-stress  the Scheme tests and the conformance corpus on build/ergo with a
#            collection every ERGO_GC_STRESS-th allocation and every
#            ERGO_GC_STRESS_FULL-th of those a full one (label gc-stress,
#            sizes in tests/CMakeLists.txt).
#
# Each job prints how long it took; docs/reliability.md records the times.
# It stops at the first job that fails, with that job's status.
set -eu
cd "$(dirname "$0")/.."
jobs=("$@")
[ ${#jobs[@]} -gt 0 ] || jobs=(build sanitize gc-stress)

# A sanitizer report ends the program with a failure status, in every
# program the suite runs (the interpreter, the robot managers, the units).
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

run_job() {
  case $1 in
    build)
      cmake -S . -B build -DERGO_GC_STRESS_TESTS=ON
      cmake --build build -j2
      ctest --test-dir build -j2 --output-on-failure -LE gc-stress
      ;;
    sanitize)
      cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DERGO_SANITIZE=address,undefined -DERGO_FUZZ=ON
      cmake --build build-asan -j2
      ctest --test-dir build-asan -j2 --output-on-failure -LE no-sanitizer
      ;;
    gc-stress)
      [ -x build/ergo ] || { echo "ci.sh: gc-stress needs build/ergo (run the build job first)"; return 1; }
      cmake -S . -B build -DERGO_GC_STRESS_TESTS=ON >/dev/null
      ctest --test-dir build -j2 --output-on-failure -L gc-stress
      ;;
    *)
      echo "ci.sh: unknown job $1 (build, sanitize, gc-stress)"
      return 2
      ;;
  esac
}

for job in "${jobs[@]}"; do
  start=$(date +%s)
  echo "=== ci: $job"
  run_job "$job"
  echo "=== ci: $job passed in $(( $(date +%s) - start )) s"
done
