# sightline::bsp — exact geometry (CGAL, private to the .cpp files) and the BSP tree.
sightline_library(bsp
  SOURCES
    audit_tree.cpp
    bsp_file.cpp
    bsp_tree.cpp
    build_baseline.cpp
    build_finalize.cpp
    build_tree.cpp
    exact_coverage.cpp
    exact_geometry.cpp
    render_painter.cpp
    traversal.cpp
  PUBLIC_DEPS sightline::raster
  PRIVATE_DEPS CGAL::CGAL fmt::fmt TBB::tbb)
# Interval arithmetic changes the rounding mode: keep the compiler from moving arithmetic across it.
set_source_files_properties(exact_geometry.cpp PROPERTIES COMPILE_OPTIONS -frounding-math)
