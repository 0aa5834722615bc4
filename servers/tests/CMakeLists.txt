# servers/tests/CMakeLists.txt — unit and end-to-end tests of the servers.
find_package(Catch2 REQUIRED)
file(GLOB SERVERS_UNIT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(servers_unit_tests ${SERVERS_UNIT_SOURCES})
target_link_libraries(servers_unit_tests PRIVATE elevator_logic sonar_logic squirrel_logic carchase_logic Catch2::Catch2)
# The protocol cases that the Unity ErgoServer's tests read too.
target_compile_definitions(servers_unit_tests PRIVATE
                           CARCHASE_PROTOCOL_CASES="${CMAKE_SOURCE_DIR}/tests/carchase/protocol-cases.txt")
add_test(NAME servers-unit COMMAND servers_unit_tests)

# End-to-end tests: the servers as programs, on pipes, terminals and loopback sockets.
set(SERVERS_CLI "${CMAKE_CURRENT_SOURCE_DIR}/cli")
add_test(NAME servers-elevator-pipe
         COMMAND bash ${SERVERS_CLI}/elevator-pipe.sh $<TARGET_FILE:ergo> $<TARGET_FILE:elevator-server> ${CMAKE_SOURCE_DIR})
add_test(NAME servers-elevator-errors
         COMMAND bash ${SERVERS_CLI}/elevator-errors.sh $<TARGET_FILE:elevator-server>)
add_test(NAME servers-elevator-tty
         COMMAND bash ${SERVERS_CLI}/elevator-tty.sh $<TARGET_FILE:ergo> $<TARGET_FILE:elevator-server> ${CMAKE_SOURCE_DIR})
add_test(NAME servers-generic-tcp
         COMMAND bash ${SERVERS_CLI}/generic-server.sh $<TARGET_FILE:generic-action-server>)
add_test(NAME servers-sonar-tcp
         COMMAND bash ${SERVERS_CLI}/sonar-server.sh $<TARGET_FILE:sonar-robot-server>)
add_test(NAME servers-sonar-scheme-client
         COMMAND bash ${SERVERS_CLI}/ergo-sonar-client.sh $<TARGET_FILE:ergo> $<TARGET_FILE:sonar-robot-server>)
add_test(NAME servers-carchase-tcp
         COMMAND bash ${SERVERS_CLI}/carchase-tcp.sh $<TARGET_FILE:carchase-server>)
add_test(NAME servers-carchase-tty
         COMMAND bash ${SERVERS_CLI}/carchase-tty.sh $<TARGET_FILE:carchase-server>)
set_tests_properties(servers-elevator-pipe servers-elevator-errors servers-elevator-tty
                     servers-generic-tcp servers-sonar-tcp servers-sonar-scheme-client
                     servers-carchase-tcp servers-carchase-tty
                     PROPERTIES TIMEOUT 120)

# The book's online programs against these servers, through ergo. They use the
# book's port 8123, as conformance cases do, hence the lock; they need the
# conformance corpus next to the checkout and fail, saying so, without it.
add_test(NAME servers-ergo-sonar
         COMMAND bash ${SERVERS_CLI}/ergo-sonar.sh $<TARGET_FILE:ergo> $<TARGET_FILE:sonar-robot-server> ${CMAKE_SOURCE_DIR})
add_test(NAME servers-ergo-sonar-example
         COMMAND bash ${SERVERS_CLI}/ergo-sonar.sh $<TARGET_FILE:ergo> $<TARGET_FILE:sonar-robot-server> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_SOURCE_DIR}/examples/sonar-robot.scm)
add_test(NAME servers-ergo-ack
         COMMAND bash ${SERVERS_CLI}/ergo-ack.sh $<TARGET_FILE:ergo> $<TARGET_FILE:generic-action-server> ${CMAKE_SOURCE_DIR})
set_tests_properties(servers-ergo-sonar servers-ergo-sonar-example servers-ergo-ack PROPERTIES
                     TIMEOUT 400 RESOURCE_LOCK tcp-port-8123)

# The Squirrel World (servers/squirrel-world): its protocol and clock over loopback,
# on ports the system chooses (port 0), so no lock is needed.
add_test(NAME servers-squirrel-tcp
         COMMAND bash ${SERVERS_CLI}/squirrel-world-tcp.sh $<TARGET_FILE:squirrel-world>)
set_tests_properties(servers-squirrel-tcp PROPERTIES TIMEOUT 120)
# Its terminal view, in a real terminal (tmux, which tests/setup.sh installs).
add_test(NAME servers-squirrel-tty
         COMMAND bash ${SERVERS_CLI}/squirrel-world-tty.sh $<TARGET_FILE:squirrel-world>)
set_tests_properties(servers-squirrel-tty PROPERTIES TIMEOUT 120)
# The book's squirrels of projects/squirrels, run by ergo against it.
add_test(NAME servers-squirrel-ergo
         COMMAND bash ${SERVERS_CLI}/squirrel-world-ergo.sh $<TARGET_FILE:ergo> $<TARGET_FILE:squirrel-world> ${CMAKE_SOURCE_DIR})
set_tests_properties(servers-squirrel-ergo PROPERTIES TIMEOUT 180)
# The book's own systematic squirrel, unchanged, whose bridge uses port 8123.
add_test(NAME servers-squirrel-book
         COMMAND bash ${SERVERS_CLI}/squirrel-world-book.sh $<TARGET_FILE:ergo> $<TARGET_FILE:squirrel-world> ${CMAKE_SOURCE_DIR})
set_tests_properties(servers-squirrel-book PROPERTIES
                     TIMEOUT 180 RESOURCE_LOCK tcp-port-8123)
# Its browser view, in headless Chromium (tests/setup.sh installs chromium and python3).
add_test(NAME servers-squirrel-browser
         COMMAND /usr/bin/python3 ${SERVERS_CLI}/squirrel-world-browser.py $<TARGET_FILE:squirrel-world>)
set_tests_properties(servers-squirrel-browser PROPERTIES TIMEOUT 120)
# projects/squirrels/tournament: two short games and the table.
add_test(NAME servers-squirrel-tournament
         COMMAND bash ${SERVERS_CLI}/squirrel-tournament.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:ergo> $<TARGET_FILE:squirrel-world>)
set_tests_properties(servers-squirrel-tournament PROPERTIES TIMEOUT 180)
