sightline_test_executable(engine
  SOURCES
    visibility_test.cpp)
