# sightline::raster — frame, camera transform, homogeneous clipping, fixed-point z-buffer, image I/O,
# and the classic 2D raster algorithms (lines, circles, fills, clipping) with the wireframe overlay.
sightline_layer(raster
  SOURCES
    backface.cpp
    binning.cpp
    circle_midpoint.cpp
    clusters.cpp
    clip_homogeneous.cpp
    clip_line_cohen_sutherland.cpp
    clip_line_liang_barsky.cpp
    clip_polygon_2d.cpp
    depth_format.cpp
    depth_sort.cpp
    depth_tie.cpp
    plane_groups.cpp
    fast_setup.cpp
    convex_pieces.cpp
    fixed_point.cpp
    exr_io.cpp
    frame_file.cpp
    image_io.cpp
    irregular_zbuffer.cpp
    line_dda.cpp
    line_midpoint.cpp
    occlusion.cpp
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
  DEPS fmt::fmt TBB::tbb PkgConfig::OPENEXR ${CMAKE_DL_LIBS})

# Only the image I/O module links OpenImageIO (its ~250 libraries are most of a second at start-up);
# raster/image_io.cpp opens it on first use. Built and installed beside libsightline.so.
# It compiles the few core sources it uses instead of linking libsightline.so, whose internals are
# hidden: the command, statically linked, opens it too, and must not load a second engine.
add_library(sightline_image_io MODULE image_io_oiio.cpp ../core/composite.cpp ../core/output_file.cpp ../core/error.cpp
  ../core/shading.cpp)
set_target_properties(sightline_image_io PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(sightline_image_io PRIVATE sightline_build_settings glm::glm fmt::fmt TBB::tbb PkgConfig::OIIO)
# Every symbol it needs is linked in (else dlopen would fail at the first PNG, not the build).
# Not under the sanitizers: clang leaves their runtime out of shared objects (the program has it).
if(NOT SIGHTLINE_SANITIZE AND NOT SIGHTLINE_FUZZ)
  target_link_options(sightline_image_io PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(sightline_image_io PROPERTIES
  OUTPUT_NAME sightline_image_io
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  INSTALL_RPATH "")

# Per-instruction-set kernels: their own flags, chosen at run time (raster/raster_isa.cpp). No FMA
# flag anywhere, and -ffp-contract=off from sightline_build_settings, so float operations round exactly
# as in the scalar reference.
set_source_files_properties(tile_kernels_avx2.cpp setup_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt")
set_source_files_properties(tile_kernels_avx512.cpp setup_kernels_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw;-mavx2;-mpopcnt")
