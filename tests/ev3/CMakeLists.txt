# tests/ev3/CMakeLists.txt — the EV3 robot managers (servers/ev3, Python) and the delivery project
# (projects/delivery): pytest units, the project's map and BAT, and ergo driving the simulated robot.
# Debian's python3 with python3-pytest (tests/setup.sh); no bytecode or cache is written into the
# source tree.
set(EV3_PYTHON /usr/bin/python3)
set(EV3_PYTEST ${EV3_PYTHON} -m pytest -q -p no:cacheprovider)
set(EV3_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# The managers, the reader and writer, the TCP library, the simulator (loopback, free ports).
add_test(NAME ev3-unit COMMAND ${EV3_PYTEST} ${CMAKE_SOURCE_DIR}/servers/ev3/tests)
set_tests_properties(ev3-unit PROPERTIES ENVIRONMENT PYTHONDONTWRITEBYTECODE=1 TIMEOUT 300)

# The delivery project's map and BAT give the book's values.
add_test(NAME ev3-delivery-map
         COMMAND $<TARGET_FILE:ergo> -f ${CMAKE_SOURCE_DIR}/tests/scheme/harness.scm
                 -f ${EV3_DIR}/test-delivery-map.scm -e "(test-summary)")

# End to end: projects/delivery/deliver, two requests on standard input, the trace checked.
add_test(NAME ev3-deliver COMMAND ${EV3_PYTEST} -k "not book" ${EV3_DIR}/test_deliver.py)
set_tests_properties(ev3-deliver PROPERTIES TIMEOUT 300
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;ERGO=$<TARGET_FILE:ergo>")

# The same with the book's own programs (delivery-main.scm, test-manager1.scm), which use
# port 8123 as conformance cases do, hence the lock. They come from the conformance
# corpus next to the checkout (or $ERGO_CONFORMANCE); without it the test fails.
if(DEFINED ENV{ERGO_CONFORMANCE})
  set(EV3_CORPUS "$ENV{ERGO_CONFORMANCE}")
else()
  set(EV3_CORPUS "${CMAKE_SOURCE_DIR}/../shared/conformance")
endif()
get_filename_component(EV3_LEGO_BOOK "${EV3_CORPUS}/book/Projects/LEGO" ABSOLUTE)
add_test(NAME ev3-book COMMAND ${EV3_PYTEST} -k book ${EV3_DIR}/test_deliver.py)
set_tests_properties(ev3-book PROPERTIES TIMEOUT 300 RESOURCE_LOCK tcp-port-8123
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;ERGO=$<TARGET_FILE:ergo>;ERGO_LEGO_BOOK=${EV3_LEGO_BOOK}")
