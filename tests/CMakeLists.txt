# One GoogleTest executable per library; one CTest entry per test (gtest_discover_tests).
include(GoogleTest)

# Number of random cases per property test: raise with -DSIGHTLINE_TEST_SCALE=10 for long runs.
set(SIGHTLINE_TEST_SCALE 1 CACHE STRING "Multiplier for randomized test case counts")

function(sightline_test_executable name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
  add_executable(${name}_tests ${ARG_SOURCES})
  target_link_libraries(${name}_tests PRIVATE ${ARG_DEPS} sightline_internal sightline_build_settings GTest::gtest GTest::gtest_main
                        Threads::Threads)
  target_compile_definitions(${name}_tests PRIVATE
    SIGHTLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SIGHTLINE_TEST_SCALE=${SIGHTLINE_TEST_SCALE})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  gtest_discover_tests(${name}_tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${ARG_LABEL}
    DISCOVERY_TIMEOUT 120)
endfunction()

add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(raster)
add_subdirectory(raycast)
add_subdirectory(bsp)
add_subdirectory(check)
add_subdirectory(engine)
add_subdirectory(survey)
add_subdirectory(app)
add_subdirectory(package)
add_subdirectory(layering)
add_subdirectory(python)
add_subdirectory(docs)
