# The `sightline` command: a thin main over the libraries.
add_executable(sightline main.cpp)
target_link_libraries(sightline PRIVATE sightline::raster CLI11::CLI11 fmt::fmt)
