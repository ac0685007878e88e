# sightline::raster — frame, camera transform, homogeneous clipping, fixed-point z-buffer, 2D raster algorithms, image I/O.
sightline_library(raster
  SOURCES
    frame.cpp
  PUBLIC_DEPS sightline::mesh glm::glm
  PRIVATE_DEPS fmt::fmt)
