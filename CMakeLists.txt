# Sightline: a C++20 visibility engine (z-buffer, BSP painter, Embree ray caster), as one library
# (sightline::sightline), the `sightline` command over it, and its tests and benchmarks.
cmake_minimum_required(VERSION 3.25)
project(sightline VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every layer's objects go into one shared library.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Tests, benchmarks and fuzzers only when Sightline is the project being built, not a subproject.
option(SIGHTLINE_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(SIGHTLINE_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(SIGHTLINE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SIGHTLINE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies sanitizers)" OFF)
option(SIGHTLINE_PYTHON "Build the Python module (python/) when pybind11, Python 3 and numpy are found" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SightlineDependencies)
include(SightlineWarnings)

# The layers, bottom to top (README, "Layers"): each includes only the ones before it.
add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(raster)
add_subdirectory(bsp)
add_subdirectory(raycast)
add_subdirectory(check)
add_subdirectory(engine)
add_subdirectory(survey)
include(SightlineLibrary)

add_subdirectory(app)
add_subdirectory(python)
include(SightlinePackage)

if(SIGHTLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SIGHTLINE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SIGHTLINE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
