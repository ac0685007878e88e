// Settings shared by the visible-surface methods that rasterize with the z-buffer's conventions
// (depth sort, scanline, Warnock): same snapping, same fill rule, same culling.
#pragma once

#include <cstdint>

#include "core/memory_budget.hpp"
#include "raster/backface.hpp"
#include "raster/fixed_point.hpp"

namespace sightline::raster {

struct SurfaceOptions {
  int subpixel_bits = kDefaultSubpixelBits;
  CullMode cull = CullMode::Auto;
  MemoryLedger* ledger = nullptr;  // counts what the frame allocates (null: its own, default budget)
};

}  // namespace sightline::raster
