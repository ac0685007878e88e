sightline_test_executable(core
  SOURCES
    camera_intrinsics_test.cpp
    lens_distortion_test.cpp
    cgroup_memory_test.cpp
    exact_orient_test.cpp
    pixel_ray_predicates_test.cpp
    pixel_ray_table_test.cpp
    exact_predicates_test.cpp
    frame_test.cpp
    large_buffer_test.cpp
    memory_test.cpp
    output_file_test.cpp
    pixel_filter_test.cpp
    pixel_ray_order_test.cpp
    shading_test.cpp
  DEPS PkgConfig::GMP CGAL::CGAL fmt::fmt)
