# install.cmake — install rules, the exported CMake package ergo::ergo, and the Debian package (cpack -G DEB).
#
# Two components: `runtime` (ergo, the robot managers, examples, documents)
# and `development` (the embedding header, libergo.a, the CMake package).
# A C++ program embeds an interpreter with
#     find_package(ergo REQUIRED)
#     target_link_libraries(controller PRIVATE ergo::ergo)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ERGO_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ergo")

# The library installs as libergo.a and is known to users as ergo::ergo.
set_target_properties(ergo_core PROPERTIES OUTPUT_NAME ergo EXPORT_NAME ergo)

install(TARGETS ergo RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
install(TARGETS ergo_core EXPORT ergoTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
# `cmake --install --strip` and cpack strip the debugging information from the
# archive too, as Debian does for static libraries (it is most of its size).
install(CODE "
  if(CMAKE_INSTALL_DO_STRIP)
    execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-debug
                    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/$<TARGET_FILE_NAME:ergo_core>\")
  endif()" COMPONENT development)
install(DIRECTORY "${CMAKE_SOURCE_DIR}/include/ergo" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        COMPONENT development FILES_MATCHING PATTERN "*.hpp")
install(EXPORT ergoTargets NAMESPACE ergo:: DESTINATION "${ERGO_CMAKE_DIR}" COMPONENT development)
configure_package_config_file("${CMAKE_SOURCE_DIR}/cmake/ergoConfig.cmake.in"
                              "${CMAKE_BINARY_DIR}/generated/ergoConfig.cmake"
                              INSTALL_DESTINATION "${ERGO_CMAKE_DIR}")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/generated/ergoConfigVersion.cmake"
                                 COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_BINARY_DIR}/generated/ergoConfig.cmake" "${CMAKE_BINARY_DIR}/generated/ergoConfigVersion.cmake"
        DESTINATION "${ERGO_CMAKE_DIR}" COMPONENT development)

# The EV3 managers are copied to the brick, so they install as files to copy.
install(DIRECTORY "${CMAKE_SOURCE_DIR}/servers/ev3/" DESTINATION "${CMAKE_INSTALL_DATADIR}/ergo/ev3"
        COMPONENT runtime
        PATTERN "tests" EXCLUDE PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE)
install(DIRECTORY "${CMAKE_SOURCE_DIR}/examples/" DESTINATION "${CMAKE_INSTALL_DOCDIR}/examples" COMPONENT runtime)
install(DIRECTORY "${CMAKE_SOURCE_DIR}/projects/" DESTINATION "${CMAKE_INSTALL_DOCDIR}/projects" COMPONENT runtime
        USE_SOURCE_PERMISSIONS)
install(DIRECTORY "${CMAKE_SOURCE_DIR}/docs/" DESTINATION "${CMAKE_INSTALL_DOCDIR}" COMPONENT runtime)
install(FILES "${CMAKE_SOURCE_DIR}/README.md" DESTINATION "${CMAKE_INSTALL_DOCDIR}" COMPONENT runtime)

# --- cpack -G DEB: ergo_VERSION_ARCH.deb and ergo-dev_VERSION_ARCH.deb ---------
set(CPACK_PACKAGE_NAME ergo)
set(CPACK_PACKAGE_VENDOR "ERGO")
set(CPACK_PACKAGE_CONTACT "ERGO developers <ergo@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "ERGO, the cognitive-robotics language of Programming Cognitive Robots")
set(CPACK_PACKAGE_DESCRIPTION
    "A Scheme interpreter hosting ERGO natively: basic action theories, nondeterministic and concurrent programs, planners, online control of robots over TCP.")
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION interpreters)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME ergo)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "graphviz")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "python3")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME ergo-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "ergo (= ${PROJECT_VERSION}), libedit-dev, libgmp-dev, libasmjit-dev, pkg-config")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SUGGESTS "cmake")
include(CPack)
