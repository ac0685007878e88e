sightline_test_executable(raycast
  SOURCES
    all_hits_test.cpp
    ray_caster_test.cpp
  DEPS sightline::raycast sightline::raster sightline::bsp TBB::tbb)
