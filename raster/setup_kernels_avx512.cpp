// The lane setup and vertex pass (raster/setup_lanes_impl_p.hpp) compiled for avx512 (8 doubles per vector).
#include "raster/setup_lanes_impl_p.hpp"

namespace sightline::raster::lanes {

Functions functions_avx512() { return {&cull_all_lanes<8>, &setup_lanes<8>, &transform_vertices<8>}; }

}  // namespace sightline::raster::lanes
