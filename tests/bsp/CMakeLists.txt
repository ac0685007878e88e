sightline_test_executable(bsp
  SOURCES
    audit_tree_test.cpp
    bsp_file_test.cpp
    bsp_tree_test.cpp
    build_tree_test.cpp
    exact_coverage_test.cpp
    hull_support_test.cpp
    render_painter_test.cpp
    traversal_test.cpp
    visible_area_test.cpp
  DEPS CGAL::CGAL TBB::tbb)
