# sightline::bsp — exact geometry (CGAL, private to the .cpp files) and the BSP tree.
sightline_library(bsp
  SOURCES
    exact_geometry.cpp
  PUBLIC_DEPS sightline::raster
  PRIVATE_DEPS CGAL::CGAL fmt::fmt)
