// test_main.cpp — the Catch2 entry point for the servers' unit tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
