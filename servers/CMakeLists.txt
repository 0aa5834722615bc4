# servers/CMakeLists.txt — the robot managers (generic action server, elevator, sonar robot, Squirrel World) and the CarChase game.
# They are separate programs: they speak to ERGO only through pipes and TCP and
# do not link the interpreter. Built into build/servers/.
find_package(fmt REQUIRED)

add_library(servers_common STATIC
  common/action.cpp
  common/action_server.cpp
  common/datum.cpp
  common/datum_reader.cpp
  common/line_splitter.cpp
  common/listener.cpp
  common/noise.cpp
  common/options.cpp
  common/seed.cpp
  common/server_options.cpp
  common/terminal.cpp)
target_include_directories(servers_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/common")
target_link_libraries(servers_common PUBLIC fmt::fmt Boost::boost Threads::Threads)
target_compile_options(servers_common PRIVATE -Wall -Wextra)

add_library(elevator_logic STATIC
  elevator-server/elevator.cpp
  elevator-server/elevator_input.cpp
  elevator-server/render.cpp)
target_include_directories(elevator_logic PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/elevator-server")
target_link_libraries(elevator_logic PUBLIC servers_common)
target_compile_options(elevator_logic PRIVATE -Wall -Wextra)

add_library(sonar_logic STATIC
  sonar-robot-server/sonar_robot.cpp
  sonar-robot-server/sonar_manager.cpp)
target_include_directories(sonar_logic PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/sonar-robot-server")
target_link_libraries(sonar_logic PUBLIC servers_common)
target_compile_options(sonar_logic PRIVATE -Wall -Wextra)

add_library(carchase_logic STATIC
  carchase/car.cpp
  carchase/chaser.cpp
  carchase/driver_link.cpp
  carchase/game.cpp
  carchase/geometry.cpp
  carchase/keyboard.cpp
  carchase/protocol.cpp
  carchase/terrain.cpp
  carchase/view.cpp
  carchase/world.cpp)
# Included as "carchase/game.hpp": the Squirrel World has a game.hpp and a world.hpp too.
target_include_directories(carchase_logic PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(carchase_logic PUBLIC servers_common)
target_compile_options(carchase_logic PRIVATE -Wall -Wextra)

# The Squirrel World: its rules (a library the unit tests use too) and its views.
set(SW_PAGE_CPP "${CMAKE_CURRENT_BINARY_DIR}/generated/web_page.cpp")
set(SW_DIR "${CMAKE_CURRENT_SOURCE_DIR}/squirrel-world")
add_custom_command(
  OUTPUT "${SW_PAGE_CPP}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/generated"
  COMMAND ${CMAKE_COMMAND} "-DIN=${SW_DIR}/page/index.html" "-DOUT=${SW_PAGE_CPP}" -P "${SW_DIR}/embed_page.cmake"
  DEPENDS "${SW_DIR}/page/index.html" "${SW_DIR}/embed_page.cmake"
  COMMENT "Embedding the Squirrel World's browser page"
  VERBATIM)
add_library(squirrel_logic STATIC
  squirrel-world/world.cpp
  squirrel-world/game.cpp
  squirrel-world/snapshot.cpp
  squirrel-world/board_text.cpp
  squirrel-world/world_server.cpp)
target_include_directories(squirrel_logic PUBLIC "${SW_DIR}")
target_link_libraries(squirrel_logic PUBLIC servers_common)
target_compile_options(squirrel_logic PRIVATE -Wall -Wextra)

add_executable(squirrel-world
  squirrel-world/main.cpp
  squirrel-world/terminal_view.cpp
  squirrel-world/web_view.cpp
  "${SW_PAGE_CPP}")
target_include_directories(squirrel-world PRIVATE "${SW_DIR}")
target_link_libraries(squirrel-world PRIVATE squirrel_logic)

add_executable(generic-action-server generic-action-server/main.cpp)
target_link_libraries(generic-action-server PRIVATE servers_common)

add_executable(elevator-server elevator-server/main.cpp)
target_link_libraries(elevator-server PRIVATE elevator_logic)

add_executable(sonar-robot-server sonar-robot-server/main.cpp)
target_link_libraries(sonar-robot-server PRIVATE sonar_logic)

add_executable(carchase-server carchase/main.cpp)
target_link_libraries(carchase-server PRIVATE carchase_logic)

foreach(server generic-action-server elevator-server sonar-robot-server squirrel-world carchase-server)
  target_compile_options(${server} PRIVATE -Wall -Wextra)
  set_target_properties(${server} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/servers")
endforeach()
# A measurement tool (not installed): round trips to a server on loopback.
add_executable(servers-roundtrip bench/roundtrip.cpp)
target_link_libraries(servers-roundtrip PRIVATE servers_common)
target_compile_options(servers-roundtrip PRIVATE -Wall -Wextra)
set_target_properties(servers-roundtrip PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/servers")

install(TARGETS generic-action-server elevator-server sonar-robot-server squirrel-world carchase-server RUNTIME DESTINATION bin)

if(ERGO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
