# fuzz.cmake — ERGO_FUZZ=ON (clang only): coverage-guided instrumentation for the libFuzzer targets of tests/fuzz.
# Combine with ERGO_SANITIZE=address,undefined so that what the fuzzer finds
# is reported where it happens. tests/fuzz/README.md says how to run them.
option(ERGO_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(ERGO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ERGO_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  message(STATUS "ERGO: fuzz targets on")
endif()
