// Flood fill and boundary fill, 4- or 8-connected, span by span with an explicit stack
// (the scanline seed fill of Smith 1979 and Heckbert, Graphics Gems 1990).
//
// A popped entry is a row, a range of x to scan and a direction; each run of region pixels found
// there is extended left and right to its full span and filled in one go. The range next to it in
// the row ahead (one pixel wider on each side for 8-connectivity) is pushed, and in the row it
// came from only the parts reaching past the span already filled there (Heckbert's leaks). The stack
// lives on the heap, so the deepest maze needs memory, never call depth: a 4096 x 4096 maze is fine.
// Row scans compare 16 bytes at a time (SSE2) where available.
//
// - flood_fill recolours the region of pixels 4/8-connected to the seed that have the seed's colour.
// - boundary_fill recolours the region of pixels connected to the seed through pixels that are not
//   the boundary colour. Pixels that already have the fill colour belong to the region and are
//   crossed like any other (the classic formulation stops at them, and so loses whatever lies
//   behind them); this needs a byte per pixel of scratch.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "raster/canvas.hpp"

namespace sightline::raster {

enum class Connectivity { Four = 4, Eight = 8 };

struct FillStats {
  std::uint64_t pixels = 0;     // pixels recoloured
  std::uint64_t spans = 0;      // runs filled
  std::uint64_t pushes = 0;     // ranges pushed on the stack
  std::uint64_t max_stack = 0;  // deepest stack, in entries
  int min_x = 0, min_y = 0, max_x = -1, max_y = -1;  // bounding box of the region (empty if none)
};

// Both return zero stats, changing nothing, when the seed is off the canvas; flood_fill also when
// the seed already has the fill colour, boundary_fill when the seed has the boundary colour.
FillStats flood_fill(Canvas& canvas, int seed_x, int seed_y, Rgba8 color, Connectivity connectivity);
FillStats boundary_fill(Canvas& canvas, int seed_x, int seed_y, Rgba8 color, Rgba8 boundary,
                        Connectivity connectivity);

// Flood fill on a width x height byte image (row-major): the region of the seed's value becomes
// `value`. Used for labelling connected components. Precondition: mask.size() == width * height.
FillStats flood_fill(std::span<std::uint8_t> mask, int width, int height, int seed_x, int seed_y, std::uint8_t value,
                     Connectivity connectivity);

}  // namespace sightline::raster
