# tests/CMakeLists.txt — unit tests (Catch2), Scheme tests, CLI tests, conformance.
find_package(Catch2 REQUIRED)
file(GLOB ERGO_UNIT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
if(ERGO_UNIT_SOURCES)
  add_executable(ergo_unit_tests ${ERGO_UNIT_SOURCES})
  target_include_directories(ergo_unit_tests PRIVATE "${CMAKE_SOURCE_DIR}/src")
  target_link_libraries(ergo_unit_tests PRIVATE ergo_core Catch2::Catch2)
  add_test(NAME unit COMMAND ergo_unit_tests)
endif()

# Collection stress (src/core/heap.hpp, Heap::set_stress) for the gc-stress
# tests: a collection at every ERGO_GC_STRESS-th allocation that misses the
# inline path (there is no inline path under stress), and every
# ERGO_GC_STRESS_FULL-th of those a full one, so that both the minor and the
# major collector run in the middle of every kind of operation.
# They are registered with -DERGO_GC_STRESS_TESTS=ON (tests/ci.sh's gc-stress
# job runs them, label gc-stress). The sizes make the job fit in CI's time
# (docs/reliability.md has the times): the Scheme test files at 100/10, but
# the three that allocate the most, and the corpus, at 1000/50.
option(ERGO_GC_STRESS_TESTS "Register the gc-stress tests (the Scheme tests and the corpus under collection stress)" OFF)
set(ERGO_GC_STRESS_ENV "ERGO_GC_STRESS=100;ERGO_GC_STRESS_FULL=10")
set(ERGO_GC_STRESS_LIGHT_ENV "ERGO_GC_STRESS=1000;ERGO_GC_STRESS_FULL=50")
set(ERGO_GC_STRESS_LIGHT_TESTS test-limits test-lists-big test-for)

# Scheme-level tests: each test-*.scm prints "ok N" lines and fails with a
# nonzero status (see tests/scheme/harness.scm). tests/scheme/ tests the
# Scheme system: it runs on the ergo program and on the plain Scheme one
# (ergo-scheme, without the ERGO and online layers); tests/ergo/ and the
# Scheme tests of tests/online/ run on the ergo program. Those on the ergo
# program run again under collection stress (prefix-gc-name, label gc-stress)
# when ERGO_GC_STRESS_TESTS is on.
function(ergo_scheme_tests prefix program dir)
  file(GLOB tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test-*.scm")
  set(variants "")
  if(ERGO_GC_STRESS_TESTS AND program STREQUAL "ergo")
    set(variants "gc-")
  endif()
  foreach(t ${tests})
    get_filename_component(name ${t} NAME_WE)
    foreach(variant "" ${variants})
      add_test(NAME ${prefix}-${variant}${name}
               COMMAND $<TARGET_FILE:${program}> -f ${CMAKE_CURRENT_SOURCE_DIR}/scheme/harness.scm -f ${t} -e "(test-summary)"
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    endforeach()
    if(variants)
      set(env "${ERGO_GC_STRESS_ENV}")
      if(name IN_LIST ERGO_GC_STRESS_LIGHT_TESTS)
        set(env "${ERGO_GC_STRESS_LIGHT_ENV}")
      endif()
      set_tests_properties(${prefix}-gc-${name} PROPERTIES ENVIRONMENT "${env}" LABELS gc-stress TIMEOUT 900)
    endif()
  endforeach()
endfunction()
ergo_scheme_tests(scheme ergo scheme)
ergo_scheme_tests(plain-scheme ergo-scheme scheme)
ergo_scheme_tests(ergo ergo ergo)
ergo_scheme_tests(online ergo online)

# No include runs up the layers (the order of ERGO_LAYERS in CMakeLists.txt).
add_test(NAME layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-layers.sh ${CMAKE_SOURCE_DIR})

# The book's conformance corpus, when ../shared/conformance is present. The
# cases listed in conformance/must-pass.txt must pass; the rest are reported.
add_test(NAME conformance
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conformance/run-conformance.sh $<TARGET_FILE:ergo>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# Some cases listen on port 8123, as do the servers' end-to-end tests.
set_tests_properties(conformance PROPERTIES RESOURCE_LOCK tcp-port-8123)
# The corpus again under collection stress.
if(ERGO_GC_STRESS_TESTS)
  add_test(NAME conformance-gc-stress
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conformance/run-conformance.sh $<TARGET_FILE:ergo>
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(conformance-gc-stress PROPERTIES ENVIRONMENT "${ERGO_GC_STRESS_LIGHT_ENV};CASE_TIMEOUT=90"
                       LABELS gc-stress RESOURCE_LOCK tcp-port-8123 TIMEOUT 1800)
endif()

# The command line and the piped REPL, end to end.
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run-cli-tests.sh $<TARGET_FILE:ergo>)

# Hostile and careless input: deep nesting, NUL, bad UTF-8, runaway macros, exit statuses.
add_test(NAME hostile-inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile-inputs.sh $<TARGET_FILE:ergo>)
set_tests_properties(hostile-inputs PROPERTIES TIMEOUT 600)

# Every program of examples/ against its expected output.
add_test(NAME examples COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples/run-example-tests.sh $<TARGET_FILE:ergo>)

# #:draw?: tmp.dot, and the picture Graphviz renders (tmp.svg, or the format asked for).
add_test(NAME plan-dot-render
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples/dot-render.sh $<TARGET_FILE:ergo>)

# Online execution end to end (tests/online/*.sh): the reactive elevator over
# TCP (Figures 6.5, 6.6) and misbehaving peers; each run is bounded by timeout.
file(GLOB ERGO_ONLINE_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/online/test-*.sh")
foreach(t ${ERGO_ONLINE_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME online-${name} COMMAND bash ${t} $<TARGET_FILE:ergo>)
endforeach()

# The REPL and its keys in a real terminal (tmux).
add_test(NAME repl-tty COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/repl-tty.sh $<TARGET_FILE:ergo>)

# Why a search found nothing: #:why #t, ERGO_WHY and ,why on programs whose failure point is known.
add_test(NAME why COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/why.sh $<TARGET_FILE:ergo>)

# The progress line of ergo-do, ergo-simplan, ergo-genplan and ergo-gendo in a real terminal (tmux).
add_test(NAME progress-tty
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress-tty.sh $<TARGET_FILE:ergo> ${CMAKE_SOURCE_DIR}/examples)

# The EV3 robot managers (servers/ev3, Python): pytest units and ergo end to end.
add_subdirectory(ev3)

# cmake --install into a temporary prefix, examples/embedding built against the
# installed package (find_package(ergo)) and run, and cpack -G DEB.
add_test(NAME install-embed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test-install.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER})

# docs/guide.md and examples/README.md: every command they show is run and its
# output compared (tests/guide/check-guide.py).
add_test(NAME guide
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/guide/check-guide.py
                 --ergo $<TARGET_FILE:ergo> --path ${CMAKE_BINARY_DIR}/servers --root ${CMAKE_SOURCE_DIR}
                 ${CMAKE_SOURCE_DIR}/docs/guide.md ${CMAKE_SOURCE_DIR}/examples/README.md)
set_tests_properties(guide PROPERTIES RESOURCE_LOCK tcp-port-8123)

# The native tier: every Scheme test file with it off and with every
# procedure compiled must print the same (tests/jit/differential.sh); and the
# conformance cases of the Scheme and offline ERGO chapters (1-5) with the
# native tier off (the whole corpus passes so too, in about four times as long).
add_test(NAME jit-differential COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/jit/differential.sh $<TARGET_FILE:ergo>)
add_test(NAME conformance-jit-off
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conformance/run-conformance.sh $<TARGET_FILE:ergo>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(conformance-jit-off PROPERTIES ENVIRONMENT "ERGO_JIT=0;ONLY=^(ch1|ch2|ch3|ch4|ch5)-"
                     RESOURCE_LOCK tcp-port-8123)

# The CarChase project (projects/carchase): its Unity scripts and its drivers.
add_subdirectory(carchase)

# Tests the sanitizer job of tests/ci.sh leaves out (label no-sanitizer), each for a reason:
# - install-embed builds examples/embedding against the installed libergo.a
#   with the plain compiler flags, and a program linking instrumented objects
#   without -fsanitize does not link (nor is a sanitized library what is installed);
# - progress-tty watches searches of tens of millions of steps redraw their
#   progress line in a terminal within a deadline; under the sanitizers they run
#   four to five times slower and miss it, which says nothing about the code.
set_tests_properties(install-embed progress-tty PROPERTIES LABELS no-sanitizer)
# Under the sanitizers every case runs some times slower: a case's timeout grows.
if(ERGO_SANITIZE)
  set_property(TEST conformance conformance-jit-off APPEND PROPERTY ENVIRONMENT "CASE_TIMEOUT=150")
endif()
