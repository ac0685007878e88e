sightline_test_executable(bsp
  SOURCES
    audit_tree_test.cpp
    bsp_file_test.cpp
    build_tree_test.cpp
    exact_coverage_test.cpp
    exact_geometry_test.cpp
    render_painter_test.cpp
    traversal_test.cpp
  DEPS sightline::bsp sightline::check sightline::raycast sightline::mesh CGAL::CGAL TBB::tbb)
