# Google Benchmark programs (outside the test run). Each prints throughput and error counters side
# by side; see README "Benchmarks" for the commands and figures.
function(sightline_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark sightline_internal sightline_build_settings)
  target_compile_definitions(${name} PRIVATE SIGHTLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SIGHTLINE_TEST_SCALE=1)
endfunction()

sightline_bench(raycast_bench raycast_bench.cpp)
target_link_libraries(raycast_bench PRIVATE nlohmann_json::nlohmann_json)

sightline_bench(check_bench check_bench.cpp)
target_link_libraries(check_bench PRIVATE nlohmann_json::nlohmann_json)

# frame_check_bench: Checker::check_frame of a 1920x1080 frame, reference included, beside the ray
# caster's frame.
sightline_bench(frame_check_bench frame_check_bench.cpp)

# The 2D raster algorithms (lines, circles, fills, clipping): one executable, raster2d_bench.
sightline_bench(raster2d_bench raster2d_bench.cpp clip2d_bench.cpp)


# zbuffer_bench: the z-buffer and its peers (bench/peers/) on the same scenes in one run, e.g.
#   build/bench/zbuffer_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
sightline_bench(zbuffer_bench
  bench_accuracy.cpp
  bench_registry.cpp
  peers/embree_peer.cpp
  peers/llvmpipe_peer.cpp
  peers/plain_embree_peer.cpp
  zbuffer_bench.cpp)
target_link_libraries(zbuffer_bench PRIVATE TBB::tbb embree
  nlohmann_json::nlohmann_json PkgConfig::OSMESA)

# bsp_bench: build (exact vs plain double), traversal and painter on generated and shared meshes.
sightline_bench(bsp_bench bsp_bench.cpp)

# aa_bench: exact area sampling per filter and every supersampling pattern, error beside speed.
sightline_bench(aa_bench aa_bench.cpp)

# visible_area_bench: exact visible area per triangle at 640x480 on a 100k scan, beside exact coverage.
sightline_bench(visible_area_bench visible_area_bench.cpp)

# mesh_report_bench: the mesh report at load, and its exact self-intersection test alone.
sightline_bench(mesh_report_bench mesh_report_bench.cpp)

# cliff_bench: scenes made to hurt (needle fans, degenerate floods, stacked coplanar faces, slivers,
# giants through the near plane), every method beside a compact sphere of as many triangles.
sightline_bench(cliff_bench cliff_bench.cpp)

# depth_tie_bench: what exact depth ties cost, each frame with them and with float32's > alone:
#   build/bench/depth_tie_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
sightline_bench(depth_tie_bench depth_tie_bench.cpp bench_registry.cpp)
target_link_libraries(depth_tie_bench PRIVATE sightline::app_commands)
target_link_libraries(visible_area_bench PRIVATE nlohmann_json::nlohmann_json)

# resolve_bench: the colour resolve against the write floor, and frames with and without colour.
sightline_bench(resolve_bench resolve_bench.cpp)
target_link_libraries(resolve_bench PRIVATE TBB::tbb)

# batch_bench: Renderer::render over a batch of cameras against a loop of single renders.
sightline_bench(batch_bench batch_bench.cpp)

# first_frame_bench: a library user's first frame against its steady ones, one process per run
# (a plain program: a first frame happens once per process), with and without prepare's typical view.
add_executable(first_frame_bench first_frame_bench.cpp)
target_link_libraries(first_frame_bench PRIVATE sightline_internal sightline_build_settings)

# plain_embree_oneshot: the one-shot peer of `render --aov` (load, BVH, one frame, the EXR), a
# plain program with no Sightline code; timed as a whole process by bench/startup_bench.sh.
add_executable(plain_embree_oneshot peers/plain_embree_oneshot.cpp)
target_link_libraries(plain_embree_oneshot PRIVATE OpenMeshCore embree TBB::tbb PkgConfig::OPENEXR nlohmann_json::nlohmann_json
  sightline_build_settings)

# distorted_bench: the z-buffer through lens distortion beside the pinhole z-buffer and the ray caster.
sightline_bench(distorted_bench distorted_bench.cpp)

# llvmpipe_check: every shared mesh drawn by Mesa's llvmpipe through OSMesa, its frames checked
# against the certified reference (a plain program, a couple of minutes).
add_executable(llvmpipe_check llvmpipe_check.cpp ${PROJECT_SOURCE_DIR}/tests/support/osmesa_frame.cpp)
target_link_libraries(llvmpipe_check PRIVATE sightline_internal sightline_build_settings PkgConfig::OSMESA nlohmann_json::nlohmann_json)
target_compile_definitions(llvmpipe_check PRIVATE SIGHTLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
