# sightline::raster — frame, camera transform, homogeneous clipping, fixed-point z-buffer, image I/O.
sightline_library(raster
  SOURCES
    backface.cpp
    binning.cpp
    clip_homogeneous.cpp
    fast_setup.cpp
    fixed_point.cpp
    frame.cpp
    image_io.cpp
    primitive_setup.cpp
    raster_isa.cpp
    render_zbuffer.cpp
    setup_kernels_avx2.cpp
    setup_kernels_avx512.cpp
    setup_kernels_scalar.cpp
    shading.cpp
    tile_kernels_avx2.cpp
    tile_kernels_avx512.cpp
    tile_kernels_scalar.cpp
    triangle_setup.cpp
    view_transform.cpp
    zbuffer_reference.cpp
    zbuffer_renderer.cpp
  PUBLIC_DEPS sightline::mesh glm::glm
  PRIVATE_DEPS fmt::fmt PkgConfig::OIIO TBB::tbb)

# Per-instruction-set kernels: their own flags, chosen at run time (raster/raster_isa.cpp). No FMA
# flag anywhere, and -ffp-contract=off from sightline_warnings, so float operations round exactly
# as in the scalar reference.
set_source_files_properties(tile_kernels_avx2.cpp setup_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt")
set_source_files_properties(tile_kernels_avx512.cpp setup_kernels_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw;-mavx2;-mpopcnt")
