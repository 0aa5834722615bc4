# tests/carchase/CMakeLists.txt — the CarChase project: the Unity scripts under Mono, and the
# book's driver and ours against the headless game.
set(CARCHASE_TESTS "${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME carchase-unity-scripts
         COMMAND bash ${CARCHASE_TESTS}/unity-scripts.sh ${CMAKE_SOURCE_DIR})
add_test(NAME carchase-unity-driver
         COMMAND bash ${CARCHASE_TESTS}/unity-driver.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:ergo>)
add_test(NAME carchase-book-car
         COMMAND bash ${CARCHASE_TESTS}/book-car.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:ergo> $<TARGET_FILE:carchase-server>)
add_test(NAME carchase-evasive-car
         COMMAND bash ${CARCHASE_TESTS}/evasive-car.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:ergo> $<TARGET_FILE:carchase-server>)
add_test(NAME carchase-play-tty
         COMMAND bash ${CARCHASE_TESTS}/play-tty.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:ergo> $<TARGET_FILE:carchase-server>)
set_tests_properties(carchase-unity-scripts carchase-unity-driver carchase-book-car carchase-evasive-car
                     carchase-play-tty PROPERTIES TIMEOUT 150)
# The drivers use the book's port 8123, as some conformance cases and servers tests do.
set_tests_properties(carchase-unity-driver carchase-book-car carchase-evasive-car carchase-play-tty
                     PROPERTIES RESOURCE_LOCK tcp-port-8123)
