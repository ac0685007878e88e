sightline_test_executable(raster
  SOURCES
    clip_homogeneous_test.cpp
    depth_sort_test.cpp
    exact_orient_test.cpp
    frame_test.cpp
    image_io_test.cpp
    image_space_methods_test.cpp
    row_span_test.cpp
    triangle_setup_test.cpp
    zbuffer_reference_test.cpp
  DEPS sightline::raster sightline::check sightline::raycast PkgConfig::GMP)
