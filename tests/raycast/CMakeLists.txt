sightline_test_executable(raycast
  SOURCES
    all_hits_test.cpp
    ray_caster_test.cpp
    ray_range_test.cpp
  DEPS TBB::tbb)
