# sightline::raster — frame, camera transform, homogeneous clipping, fixed-point z-buffer, image I/O.
sightline_library(raster
  SOURCES
    backface.cpp
    clip_homogeneous.cpp
    depth_sort.cpp
    exact_orient.cpp
    fixed_point.cpp
    frame.cpp
    image_io.cpp
    primitive_setup.cpp
    scanline_surfaces.cpp
    shading.cpp
    surface_list.cpp
    triangle_setup.cpp
    view_polygons.cpp
    view_transform.cpp
    warnock.cpp
    zbuffer_reference.cpp
  PUBLIC_DEPS sightline::mesh glm::glm
  PRIVATE_DEPS fmt::fmt PkgConfig::OIIO PkgConfig::GMP)
