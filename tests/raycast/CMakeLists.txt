sightline_test_executable(raycast
  SOURCES
    ray_caster_test.cpp
  DEPS sightline::raycast sightline::raster TBB::tbb)
