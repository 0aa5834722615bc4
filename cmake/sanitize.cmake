# sanitize.cmake — ERGO_SANITIZE=address,undefined: builds every target with those sanitizers.
# The value is a comma-separated list handed to -fsanitize=. A sanitizer
# report stops the program (no recovery), so a test that trips one fails.
# Conservative stack scanning reads whole stack frames, redzones included:
# the functions that do it are marked ERGO_NO_SANITIZE_ADDRESS (core/heap.hpp),
# and ASan's fake stacks for use-after-return are kept off (src/app/asan_options.cpp)
# because locals moved there would be invisible to the scan.
set(ERGO_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
if(ERGO_SANITIZE)
  set(_ergo_san_flags -fsanitize=${ERGO_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(ERGO_SANITIZE MATCHES "address" AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    list(APPEND _ergo_san_flags -fsanitize-address-use-after-return=never)
  endif()
  add_compile_options(${_ergo_san_flags})
  add_link_options(-fsanitize=${ERGO_SANITIZE})
  message(STATUS "ERGO: sanitizers ${ERGO_SANITIZE}")
endif()
