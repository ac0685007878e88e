# The 2D raster algorithms (lines, circles, fills, clipping): one executable, raster2d_bench.
add_executable(raster2d_bench raster2d_bench.cpp clip2d_bench.cpp)
target_link_libraries(raster2d_bench PRIVATE sightline::raster sightline_warnings benchmark::benchmark)
