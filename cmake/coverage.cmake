# coverage.cmake — ERGO_COVERAGE=ON: gcov counters in every target, written at exit (exit_process).
# Measure with: cmake -S . -B build-cov -DERGO_COVERAGE=ON && cmake --build build-cov -j2 &&
#   ctest --test-dir build-cov && gcovr -r . build-cov  (docs/reliability.md has the per-layer command).
option(ERGO_COVERAGE "Build with gcov coverage counters" OFF)
if(ERGO_COVERAGE)
  add_compile_options(--coverage -O1 -fno-inline)
  add_compile_definitions(ERGO_COVERAGE=1)
  add_link_options(--coverage)
  message(STATUS "ERGO: coverage counters on")
endif()
