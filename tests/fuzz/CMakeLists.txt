# tests/fuzz/CMakeLists.txt — the libFuzzer targets (ERGO_FUZZ=ON, clang) and their short runs in ctest.
# README.md says how to run them for long. Each short run starts from the seed
# corpora (regressions/ first, then the Scheme tests, the examples, the book's
# programs, seeds/) and
# fails on the first crash, leak, sanitizer report or property violation.
add_library(ergo_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(ergo_fuzz_support PUBLIC "${CMAKE_SOURCE_DIR}/src")
target_link_libraries(ergo_fuzz_support PUBLIC ergo_core)

function(ergo_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

ergo_fuzz_target(fuzz_read_print ergo_fuzz_support)
ergo_fuzz_target(fuzz_eval ergo_fuzz_support)
ergo_fuzz_target(fuzz_online_action ergo_fuzz_support)
ergo_fuzz_target(fuzz_server_datum servers_common)

set(_seeds "${CMAKE_CURRENT_SOURCE_DIR}/seeds")
set(_book "${CMAKE_SOURCE_DIR}/../shared/conformance/book")
set(_scheme_seeds "${_seeds}/scheme" "${CMAKE_SOURCE_DIR}/tests/scheme" "${CMAKE_SOURCE_DIR}/examples" "${_book}")
set(_peer_seeds "${_seeds}/peer")
set(_run "${CMAKE_CURRENT_SOURCE_DIR}/run-fuzz.sh")
# FUZZ_SECONDS (environment) lengthens the short runs.
foreach(t read_print eval online_action server_datum)
  if(t STREQUAL "online_action" OR t STREQUAL "server_datum")
    set(seeds ${_peer_seeds})
  else()
    set(seeds ${_scheme_seeds})
  endif()
  add_test(NAME fuzz-${t} COMMAND ${_run} $<TARGET_FILE:fuzz_${t}> 20
                         ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t} ${seeds})
  set_tests_properties(fuzz-${t} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
