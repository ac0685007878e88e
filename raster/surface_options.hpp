// Settings shared by the visible-surface methods that rasterize with the z-buffer's conventions
// (depth sort, scanline, Warnock): same snapping, same fill rule, same culling.
#pragma once

#include <cstdint>

#include "raster/backface.hpp"
#include "raster/fixed_point.hpp"

namespace sightline::raster {

struct SurfaceOptions {
  int subpixel_bits = kDefaultSubpixelBits;
  CullMode cull = CullMode::Auto;
  std::uint64_t memory_budget_bytes = 0;  // 0: 80% of physical memory (core/memory_budget.hpp)
};

}  // namespace sightline::raster
