# sightline::raster — frame, camera transform, homogeneous clipping, fixed-point z-buffer, image I/O.
sightline_library(raster
  SOURCES
    backface.cpp
    clip_homogeneous.cpp
    composite.cpp
    fixed_point.cpp
    frame.cpp
    image_io.cpp
    primitive_setup.cpp
    shading.cpp
    triangle_setup.cpp
    view_transform.cpp
    zbuffer_reference.cpp
  PUBLIC_DEPS sightline::mesh glm::glm
  PRIVATE_DEPS fmt::fmt PkgConfig::OIIO)
