# Google Benchmark programs (outside the default test run). Run from the build tree, e.g.
#   build/bench/zbuffer_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
# zbuffer_bench: the z-buffer and its peers (bench/peers/) on the same scenes in one run.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(zbuffer_bench
  bench_accuracy.cpp
  bench_registry.cpp
  peers/embree_peer.cpp
  peers/llvmpipe_peer.cpp
  zbuffer_bench.cpp)
target_include_directories(zbuffer_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(zbuffer_bench PRIVATE SIGHTLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(zbuffer_bench PRIVATE sightline::raster sightline::raycast sightline::check sightline_warnings
  benchmark::benchmark TBB::tbb nlohmann_json::nlohmann_json PkgConfig::OSMESA)
