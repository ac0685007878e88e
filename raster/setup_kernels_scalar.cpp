// The lane setup and vertex pass (raster/setup_lanes_impl_p.hpp) compiled for scalar (2 doubles per vector).
#include "raster/setup_lanes_impl_p.hpp"

namespace sightline::raster::lanes {

Functions functions_scalar() { return {&cull_all_lanes<2>, &setup_lanes<2>, &transform_vertices<2>}; }

}  // namespace sightline::raster::lanes
