# servers/tests/CMakeLists.txt — unit and end-to-end tests of the servers.
