# sightline::raster — frame, camera transform, homogeneous clipping, fixed-point z-buffer, image I/O,
# and the classic 2D raster algorithms (lines, circles, fills, clipping) with the wireframe overlay.
sightline_library(raster
  SOURCES
    backface.cpp
    circle_midpoint.cpp
    clip_homogeneous.cpp
    clip_line_cohen_sutherland.cpp
    clip_line_liang_barsky.cpp
    clip_polygon_2d.cpp
    depth_sort.cpp
    exact_orient.cpp
    fixed_point.cpp
    frame.cpp
    image_io.cpp
    line_dda.cpp
    line_midpoint.cpp
    polygon_fill.cpp
    primitive_setup.cpp
    scanline_surfaces.cpp
    shading.cpp
    span_fill.cpp
    surface_list.cpp
    triangle_setup.cpp
    view_polygons.cpp
    view_transform.cpp
    warnock.cpp
    wireframe.cpp
    zbuffer_reference.cpp
  PUBLIC_DEPS sightline::mesh glm::glm
  PRIVATE_DEPS fmt::fmt PkgConfig::OIIO PkgConfig::GMP)
