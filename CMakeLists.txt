# CMakeLists.txt — builds the ergo interpreter, its library, and the tests.
cmake_minimum_required(VERSION 3.20)
project(ergo VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS ON)   # computed goto and flexible array members (GNU)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g")

option(ERGO_BUILD_TESTS "Build the test suite" ON)
include(cmake/sanitize.cmake)
include(cmake/coverage.cmake)
include(cmake/fuzz.cmake)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
find_path(GMP_INCLUDE_DIR gmp.h REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(asmjit REQUIRED CONFIG)   # the native tier's assembler (src/jit)

# --- the Scheme libraries of lib/ergo, compiled into the binary -------------
# Load order matters: each file may use what the earlier ones define.
set(ERGO_SCHEME_LIBS
  ergo/prelude.scm
  ergo/lists.scm
  ergo/vectors.scm
  ergo/hashes.scm
  ergo/arrays.scm
  ergo/structs.scm
  ergo/ports.scm
  ergo/r7rs.scm
  ergo/functions.scm
  ergo/libraries.scm
  ergo/match.scm
  ergo/sets.scm
  ergo/states.scm
  ergo/online.scm
)
list(TRANSFORM ERGO_SCHEME_LIBS PREPEND "${CMAKE_SOURCE_DIR}/lib/" OUTPUT_VARIABLE ERGO_SCHEME_LIB_PATHS)
set(ERGO_EMBEDDED_CPP "${CMAKE_BINARY_DIR}/generated/embedded_libraries.cpp")
add_custom_command(
  OUTPUT "${ERGO_EMBEDDED_CPP}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/generated"
  COMMAND ${CMAKE_COMMAND} "-DOUT=${ERGO_EMBEDDED_CPP}" "-DROOT=${CMAKE_SOURCE_DIR}/lib"
          "-DINPUTS=${ERGO_SCHEME_LIBS}" -P "${CMAKE_SOURCE_DIR}/cmake/embed.cmake"
  DEPENDS ${ERGO_SCHEME_LIB_PATHS} "${CMAKE_SOURCE_DIR}/cmake/embed.cmake"
  COMMENT "Embedding lib/ergo Scheme libraries"
  VERBATIM)

# --- the interpreter, one object library per layer ----------------------------
# The layers, lowest first; a layer includes only the layers below it
# (docs/architecture.md; tests/check-layers.sh checks it).
set(ERGO_LAYERS
  "core:core"           # values, objects, heap, symbols, errors, the GIL, the Interp
  "data:data"           # numbers, strings, hash tables, structs, ports, regexps
  "text:read print"     # the reader and the printers
  "runtime:runtime"     # the Scheme builtins, by family
  "front:expand compile"  # macro expansion and the compiler
  "vm:vm"               # the bytecode machine, calls, continuations
  "native:jit"          # the native tier: bytecode compiled to machine code
  "ergo:ergo"           # the ERGO engine
  "online:online"       # threads, channels, TCP, online interfaces
  "api:api"             # the embedding API (include/ergo/)
  "app:app"             # the command line and the REPL
)
set(ERGO_LAYER_TARGETS)
foreach(entry ${ERGO_LAYERS})
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 layer)
  list(GET parts 1 folders)
  string(REPLACE " " ";" folders "${folders}")
  set(srcs)
  foreach(folder ${folders})
    file(GLOB folder_srcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/${folder}/*.cpp")
    list(APPEND srcs ${folder_srcs})
  endforeach()
  list(REMOVE_ITEM srcs "${CMAKE_SOURCE_DIR}/src/app/main.cpp")
  add_library(layer_${layer} OBJECT ${srcs})
  target_include_directories(layer_${layer}
    PUBLIC "${CMAKE_SOURCE_DIR}/include"
    PRIVATE "${CMAKE_SOURCE_DIR}/src" ${GMP_INCLUDE_DIR})
  target_link_libraries(layer_${layer} PRIVATE Threads::Threads PkgConfig::LIBEDIT Boost::boost asmjit::asmjit)
  target_compile_options(layer_${layer} PRIVATE -Wall -Wextra -Wno-unused-parameter -fno-strict-aliasing)
  list(APPEND ERGO_LAYER_TARGETS layer_${layer})
endforeach()

# The whole interpreter as one static library (the ergo program, the unit tests).
set(ERGO_LAYER_OBJECTS)
foreach(t ${ERGO_LAYER_TARGETS})
  list(APPEND ERGO_LAYER_OBJECTS $<TARGET_OBJECTS:${t}>)
endforeach()
add_library(ergo_core STATIC ${ERGO_LAYER_OBJECTS} "${ERGO_EMBEDDED_CPP}")
target_include_directories(ergo_core
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_SOURCE_DIR}/src" ${GMP_INCLUDE_DIR})
# Boost is header-only here: a program linking the installed library needs
# libedit, GMP and asmjit but not Boost (cmake/install.cmake exports this target).
target_link_libraries(ergo_core PUBLIC Threads::Threads
                      PRIVATE PkgConfig::LIBEDIT PkgConfig::GMP "$<BUILD_INTERFACE:Boost::boost>" asmjit::asmjit)
target_compile_options(ergo_core PRIVATE -Wall -Wextra -Wno-unused-parameter -fno-strict-aliasing)

add_executable(ergo "${CMAKE_SOURCE_DIR}/src/app/main.cpp")
target_link_libraries(ergo PRIVATE ergo_core)
target_compile_options(ergo PRIVATE -Wall -Wextra)

# --- tests ------------------------------------------------------------------------
if(ERGO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- the robot managers of servers/ (separate programs, in build/servers/) ------
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
add_subdirectory(servers)

# --- install rules, the CMake package, the Debian package -------------------------
include(cmake/install.cmake)

# --- fuzz targets (ERGO_FUZZ=ON, clang) ------------------------------------------
if(ERGO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
