# Builds the example against an installed Sightline: cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(sightline_examples LANGUAGES CXX)
find_package(sightline 0.1 CONFIG REQUIRED)
add_executable(two_methods two_methods.cpp)
target_link_libraries(two_methods PRIVATE sightline::sightline)
add_executable(error_kinds error_kinds.cpp)
target_link_libraries(error_kinds PRIVATE sightline::sightline)
