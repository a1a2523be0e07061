# A third-party planner's force-closure test gated by fcv (docs/gate.md §CMake): the plugin and its gate in three
# lines. Configure with -DCMAKE_PREFIX_PATH=<fcv install prefix> (or -Dfcv_DIR=<fcv build directory>), then ctest.
cmake_minimum_required(VERSION 3.22)
project(textbook_gate LANGUAGES CXX)
include(CTest)

find_package(fcv REQUIRED)
add_library(textbook MODULE predicate.cpp)
target_link_libraries(textbook PRIVATE fcv::predicate)
fcv_add_gate(NAME textbook-gate CONFIG gate.toml PLUGINS textbook)

target_compile_options(textbook PRIVATE -ffp-contract=off)  # a planner's float code, as it ships
