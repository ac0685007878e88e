# Google Benchmark programs (outside the test run).
add_executable(bsp_bench bsp_bench.cpp)
target_link_libraries(bsp_bench PRIVATE benchmark::benchmark sightline_warnings sightline::bsp sightline::check
                                        sightline::raycast sightline::mesh)
target_include_directories(bsp_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bsp_bench PRIVATE SIGHTLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
