# A program that embeds hydestoc through its installed CMake package
# (tests/cli/package_test.sh builds it against a prefix).
cmake_minimum_required(VERSION 3.25)
project(hydestoc_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hydestoc 0.1 REQUIRED CONFIG)
add_executable(embed main.cpp)
# The local rig, and the campaign's options that make its setup from files.
target_link_libraries(embed PRIVATE hydestoc::rig hydestoc::campaign)
target_compile_definitions(embed PRIVATE EMBED_CONFIG_DIR="${hydestoc_CONFIG_DIR}")
