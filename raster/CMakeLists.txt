# sightline::raster — frame, camera transform, homogeneous clipping, fixed-point z-buffer, image I/O,
# and the classic 2D raster algorithms (lines, circles, fills, clipping) with the wireframe overlay.
sightline_layer(raster
  SOURCES
    backface.cpp
    binning.cpp
    circle_midpoint.cpp
    clip_homogeneous.cpp
    clip_line_cohen_sutherland.cpp
    clip_line_liang_barsky.cpp
    clip_polygon_2d.cpp
    depth_format.cpp
    depth_sort.cpp
    depth_tie.cpp
    fast_setup.cpp
    convex_pieces.cpp
    fixed_point.cpp
    image_io.cpp
    line_dda.cpp
    line_midpoint.cpp
    polygon_fill.cpp
    primitive_setup.cpp
    raster_isa.cpp
    render_zbuffer.cpp
    scanline_surfaces.cpp
    setup_kernels_avx2.cpp
    setup_kernels_avx512.cpp
    setup_kernels_scalar.cpp
    span_fill.cpp
    supersample.cpp
    surface_list.cpp
    tile_kernels_avx2.cpp
    tile_kernels_avx512.cpp
    tile_kernels_scalar.cpp
    triangle_setup.cpp
    view_polygons.cpp
    warnock.cpp
    wireframe.cpp
    zbuffer_reference.cpp
    zbuffer_renderer.cpp
  DEPS fmt::fmt PkgConfig::OIIO TBB::tbb)

# Per-instruction-set kernels: their own flags, chosen at run time (raster/raster_isa.cpp). No FMA
# flag anywhere, and -ffp-contract=off from sightline_build_settings, so float operations round exactly
# as in the scalar reference.
set_source_files_properties(tile_kernels_avx2.cpp setup_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt")
set_source_files_properties(tile_kernels_avx512.cpp setup_kernels_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw;-mavx2;-mpopcnt")
