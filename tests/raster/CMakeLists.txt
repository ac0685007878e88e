sightline_test_executable(raster
  SOURCES
    frame_test.cpp
  DEPS sightline::raster)
