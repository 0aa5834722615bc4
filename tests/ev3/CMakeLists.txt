# tests/ev3/CMakeLists.txt — the EV3 robot managers of servers/ev3 (Python): their pytest units.
# Debian's python3 with python3-pytest (tests/setup.sh); no bytecode or cache is written
# into the source tree.
set(EV3_PYTHON /usr/bin/python3)
set(EV3_PYTEST ${EV3_PYTHON} -m pytest -q -p no:cacheprovider)
add_test(NAME ev3-unit COMMAND ${EV3_PYTEST} ${CMAKE_SOURCE_DIR}/servers/ev3/tests)
set_tests_properties(ev3-unit PROPERTIES ENVIRONMENT PYTHONDONTWRITEBYTECODE=1 TIMEOUT 300)
