sightline_test_executable(raster
  SOURCES
    clip_homogeneous_test.cpp
    frame_test.cpp
    image_io_test.cpp
    triangle_setup_test.cpp
    fast_setup_test.cpp
    zbuffer_fast_test.cpp
    zbuffer_reference_test.cpp
  DEPS sightline::raster TBB::tbb fmt::fmt nlohmann_json::nlohmann_json)
