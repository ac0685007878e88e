sightline_test_executable(raster
  SOURCES
    backface_test.cpp
    circle_midpoint_test.cpp
    clusters_test.cpp
    occlusion_test.cpp
    plane_groups_test.cpp
    convex_pieces_test.cpp
    clip_homogeneous_test.cpp
    clip_line_test.cpp
    depth_format_test.cpp
    depth_sort_test.cpp
    depth_tie_test.cpp
    frame_file_test.cpp
    image_io_test.cpp
    image_space_methods_test.cpp
    irregular_zbuffer_test.cpp
    line_midpoint_test.cpp
    polygon_fill_test.cpp
    rasterize_triangle_test.cpp
    row_span_test.cpp
    span_fill_test.cpp
    supersample_test.cpp
    triangle_setup_test.cpp
    fast_setup_test.cpp
    wireframe_test.cpp
    zbuffer_fast_test.cpp
    zbuffer_orthographic_test.cpp
    zbuffer_reference_test.cpp
  DEPS sightline::app_commands PkgConfig::GMP TBB::tbb fmt::fmt nlohmann_json::nlohmann_json)

# Sutherland-Hodgman against CGAL's exact Boolean operations: its own executable, since CGAL is
# slow to compile and the raster library itself never sees it.
sightline_test_executable(clip_polygon_2d
  SOURCES
    clip_polygon_2d_test.cpp
  DEPS CGAL::CGAL fmt::fmt)
