# CMakeLists.txt — a robot controller in C++ that embeds ERGO through the installed package.
cmake_minimum_required(VERSION 3.20)
project(lamp-controller LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(ergo 1.0 REQUIRED)
add_executable(lamp-controller controller.cpp)
target_link_libraries(lamp-controller PRIVATE ergo::ergo)
