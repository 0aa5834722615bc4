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

# --- the Scheme files of lib/ergo, compiled into the binary -------------------
# Which files a program loads, and in what order, is its installer table's
# business (core/install.hpp); every file is embedded.
file(GLOB ERGO_SCHEME_LIB_PATHS CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/lib/ergo/*.scm")
set(ERGO_SCHEME_LIBS)
foreach(path ${ERGO_SCHEME_LIB_PATHS})
  file(RELATIVE_PATH rel "${CMAKE_SOURCE_DIR}/lib" "${path}")
  list(APPEND ERGO_SCHEME_LIBS "${rel}")
endforeach()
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
  "front:front"         # macro expansion and the compiler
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

target_sources(layer_core PRIVATE "${ERGO_EMBEDDED_CPP}")

# The objects of the layers up to `last` (a layer name of ERGO_LAYERS).
function(ergo_layer_objects out last)
  set(objs)
  foreach(t ${ERGO_LAYER_TARGETS})
    list(APPEND objs $<TARGET_OBJECTS:${t}>)
    if(t STREQUAL "layer_${last}")
      break()
    endif()
  endforeach()
  set(${out} ${objs} PARENT_SCOPE)
endfunction()

# Start-up: an executable that maps fewer shared objects starts faster (the
# dynamic linker's work and its page faults are a sixth of an empty
# program's time). When Debian's static archives of libedit (with the
# terminfo, libbsd and libmd it needs), GMP and the C++ runtime are there,
# the ergo executables link them in; libc stays shared.
set(ERGO_STATIC_ARCHIVES)
foreach(lib edit tinfo bsd md gmp)
  find_library(ERGO_STATIC_${lib} NAMES lib${lib}.a)
  if(NOT ERGO_STATIC_${lib})
    set(ERGO_STATIC_ARCHIVES)
    break()
  endif()
  list(APPEND ERGO_STATIC_ARCHIVES "${ERGO_STATIC_${lib}}")
endforeach()
function(ergo_static_deps exe)
  if(ERGO_STATIC_ARCHIVES)
    set_target_properties(${exe} PROPERTIES ERGO_STATIC_DEPS ON)
  endif()
  target_link_options(${exe} PRIVATE -static-libstdc++ -static-libgcc)
endfunction()

# A program: the objects of some layers, its installer table
# (src/api/programs/<table>.cpp) and main.cpp. The interpreter library of
# the ergo program holds every layer (the unit tests link it too).
function(ergo_program_library name table)
  add_library(${name} STATIC ${ARGN} "${CMAKE_SOURCE_DIR}/src/api/programs/${table}.cpp")
  target_include_directories(${name}
    PUBLIC "$<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>"
    PRIVATE "${CMAKE_SOURCE_DIR}/src" ${GMP_INCLUDE_DIR})
  # Boost is header-only here: a program linking the installed library needs
  # libedit, GMP and asmjit but not Boost (cmake/install.cmake exports ergo_core).
  # A target that links the library with the property ERGO_STATIC_DEPS (the
  # ergo and ergo-scheme executables, see ergo_static_deps) gets the static
  # archives of libedit and GMP instead of the shared ones; any other (an
  # embedding program) gets the shared libraries.
  set(static_deps "$<BOOL:$<TARGET_PROPERTY:ERGO_STATIC_DEPS>>")
  target_link_libraries(${name} PUBLIC Threads::Threads
                        PRIVATE "$<$<NOT:${static_deps}>:PkgConfig::LIBEDIT>" "$<$<NOT:${static_deps}>:PkgConfig::GMP>"
                        "$<BUILD_INTERFACE:Boost::boost>" asmjit::asmjit)
  foreach(archive ${ERGO_STATIC_ARCHIVES})
    target_link_libraries(${name} PRIVATE "$<BUILD_INTERFACE:$<${static_deps}:${archive}>>")
  endforeach()
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-unused-parameter -fno-strict-aliasing)
endfunction()

ergo_layer_objects(ERGO_ALL_OBJECTS app)
ergo_program_library(ergo_core ergo ${ERGO_ALL_OBJECTS})
add_executable(ergo "${CMAKE_SOURCE_DIR}/src/app/main.cpp")
target_link_libraries(ergo PRIVATE ergo_core)
ergo_static_deps(ergo)
target_compile_options(ergo PRIVATE -Wall -Wextra)

# The plain Scheme program (with the native tier), without the ERGO and
# online layers: the proof
# that the layers below ERGO stand on their own. Same objects, no second
# compilation.
ergo_layer_objects(ERGO_SCHEME_OBJECTS native)
ergo_program_library(ergo_scheme_core scheme ${ERGO_SCHEME_OBJECTS}
  $<TARGET_OBJECTS:layer_api> $<TARGET_OBJECTS:layer_app>)
add_executable(ergo-scheme "${CMAKE_SOURCE_DIR}/src/app/main.cpp")
target_link_libraries(ergo-scheme PRIVATE ergo_scheme_core)
ergo_static_deps(ergo-scheme)
target_compile_options(ergo-scheme PRIVATE -Wall -Wextra)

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
