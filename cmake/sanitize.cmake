# sanitize.cmake — ERGO_SANITIZE=address,undefined: builds every target with those sanitizers.
# The value is a comma-separated list handed to -fsanitize=. A sanitizer
# report stops the program (no recovery), so a test that trips one fails.
# Conservative stack scanning reads whole stack frames, redzones included:
# the functions that do it are marked ERGO_NO_SANITIZE_ADDRESS (core/heap.hpp),
# and ASan's fake stacks for use-after-return are kept off (src/app/asan_options.cpp)
# because locals moved there would be invisible to the scan.
# ERGO_SANITIZE_FLAGS replace the optimisation and debug flags of the default
# build type: -O1 with line tables compiles and runs the whole suite in about
# half the time of -O2 -g, and reports still name the file and line.
set(ERGO_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
set(ERGO_SANITIZE_FLAGS "-O1 -g1" CACHE STRING "Optimisation and debug flags of a sanitizer build")
if(ERGO_SANITIZE)
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "${ERGO_SANITIZE_FLAGS}")
  set(_ergo_san_flags -fsanitize=${ERGO_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(ERGO_SANITIZE MATCHES "address" AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    list(APPEND _ergo_san_flags -fsanitize-address-use-after-return=never)
  endif()
  add_compile_options(${_ergo_san_flags})
  add_link_options(-fsanitize=${ERGO_SANITIZE})
  message(STATUS "ERGO: sanitizers ${ERGO_SANITIZE}")
endif()
