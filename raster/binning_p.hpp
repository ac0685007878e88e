// Binning set-up triangles into screen tiles: the compact record the tile loop reads, and which
// tiles a record goes to (its pixel bounds, minus the tiles an exact edge test shows it misses).
#pragma once

#include <cstdint>

#include "raster/binned_edges_p.hpp"
#include "raster/binned_triangle_p.hpp"
#include "raster/triangle_setup.hpp"

namespace sightline::raster {

struct TileGrid {
  int width = 1, height = 1;  // image, pixels
  int columns = 1, rows = 1;  // tiles
  int subpixel_bits = kDefaultSubpixelBits;
  int count() const { return columns * rows; }
};

TileGrid make_tile_grid(int width, int height, int subpixel_bits);

// The record of a set-up triangle of primitive `id` (see binned::Triangle for its contract).
binned::Triangle make_record(const TriangleSetup& t, std::uint32_t id, const TileGrid& grid);

// True when some sample of the pixel rectangle [x0, x1] x [y0, y1] may be covered by t (false
// means certainly none: an edge is below its bias, or above area2, at every sample).
inline bool may_cover_rect(const binned::Edges& t, int x0, int y0, int x1, int y1, const TileGrid& grid) {
  const std::int64_t step = std::int64_t{1} << grid.subpixel_bits;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t e = t.e_first[i] + t.a[i] * step * (x0 - t.min_x) + t.b[i] * step * (y0 - t.min_y);
    const std::int64_t ex = t.a[i] * step * (x1 - x0), ey = t.b[i] * step * (y1 - y0);
    const std::int64_t lo = e + (ex < 0 ? ex : 0) + (ey < 0 ? ey : 0);
    const std::int64_t hi = e + (ex > 0 ? ex : 0) + (ey > 0 ? ey : 0);
    if (hi < ((t.bias >> i) & 1) || lo > t.area2) return false;
  }
  return true;
}

// Calls visit(tile index) for every tile t is binned to, in row-major order; returns how many
// tiles of its bounds were skipped because it certainly misses them.
// (Only for the portable translation units: binned::Edges is local to each.)
template <class Visit>
std::uint32_t for_each_binned_tile(const binned::Triangle& t, const TileGrid& grid, Visit&& visit) {
  constexpr int kT = binned::kTileSize;
  const int min_x = t.min_x_tier & binned::kMinXMask;
  const int tx0 = min_x / kT, tx1 = t.max_x / kT, ty0 = t.min_y / kT, ty1 = t.max_y / kT;
  if ((tx0 == tx1 && ty0 == ty1) || t.z_bound < 0.0f) {  // one tile, or a point record (no edges, <= 2 x 2 tiles)
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx) visit(ty * grid.columns + tx);
    return 0;
  }
  const binned::Edges edges = binned::expand(t, grid.width, grid.height, grid.subpixel_bits);
  std::uint32_t skipped = 0;
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) {
      const int x0 = tx * kT > min_x ? tx * kT : min_x, x1 = tx * kT + kT - 1 < t.max_x ? tx * kT + kT - 1 : t.max_x;
      const int y0 = ty * kT > t.min_y ? ty * kT : t.min_y, y1 = ty * kT + kT - 1 < t.max_y ? ty * kT + kT - 1 : t.max_y;
      if (may_cover_rect(edges, x0, y0, x1, y1, grid))
        visit(ty * grid.columns + tx);
      else
        ++skipped;
    }
  return skipped;
}

}  // namespace sightline::raster
