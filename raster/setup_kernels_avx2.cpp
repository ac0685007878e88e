// The lane setup and vertex pass (raster/setup_lanes_impl_p.hpp) compiled for avx2 (4 doubles per vector).
#include "raster/setup_lanes_impl_p.hpp"

namespace sightline::raster::lanes {

Functions functions_avx2() { return {&cull_all_lanes<4>, &setup_lanes<4>, &transform_vertices<4>}; }

}  // namespace sightline::raster::lanes
