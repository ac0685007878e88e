# sightline::bsp — exact geometry (CGAL, private to the .cpp files) and the BSP tree.
sightline_layer(bsp
  SOURCES
    audit_tree.cpp
    bsp_file.cpp
    bsp_tree.cpp
    build_baseline.cpp
    build_finalize.cpp
    build_tree.cpp
    exact_coverage.cpp
    hull_support.cpp
    render_painter.cpp
    screen_fragments.cpp
    traversal.cpp
    visible_area.cpp
  DEPS CGAL::CGAL fmt::fmt TBB::tbb)
