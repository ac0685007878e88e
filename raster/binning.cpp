#include "raster/binning_p.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <sightline/error.hpp>

namespace sightline::raster {
namespace {

// The kernels' lanes for t (binned::Tier). Every block the tile loop visits holds a sample Q of
// t's pixel bounds, which lie inside the bounding box of its vertices (width bw, height bh); as
// E_i(Q) = a_i (Q.x - x_from) + b_i (Q.y - y_from) with the vertex `from` in the box,
// |E_i(Q)| <= |a_i| bw + |b_i| bh. Every lane of the block is within 7 pixels of Q in x and y,
// so |E_i| <= |a_i| (bw + 7 step) + |b_i| (bh + 7 step) =: reach_i there. With reach = max_i
// reach_i: int32 lanes are exact when reach < 2^31, doubles when reach < 2^53, else the kernels
// need int64 (|E| < 2^62 for every sample within the guard band). The same bound also covers
// E at the first sample of the bounds, stored as int32 in tier 32, and every partial sum the
// tier-32 kernels form (each is an edge value at a sample of the block, or a * step * k or
// b * step * k with k <= 7). setup_lanes_impl_p.hpp computes the same bound.
std::uint8_t tier_of(const TriangleSetup& t, int subpixel_bits) {
  const std::int64_t pad = 7 * (std::int64_t{1} << subpixel_bits);
  const auto& v = t.vertex;
  const std::int64_t bw = std::max({v[0].x, v[1].x, v[2].x}) - std::min({v[0].x, v[1].x, v[2].x}) + pad;
  const std::int64_t bh = std::max({v[0].y, v[1].y, v[2].y}) - std::min({v[0].y, v[1].y, v[2].y}) + pad;
  std::int64_t reach = 0;
  for (int i = 0; i < 3; ++i)  // each term <= 2^30 (2^30 + 2^19)
    reach = std::max(reach, std::abs(t.a[i]) * bw + std::abs(t.b[i]) * bh);
  if (reach < (std::int64_t{1} << 31)) return binned::kTier32;
  if (reach < (std::int64_t{1} << 53)) return binned::kTier53;
  return binned::kTier64;
}

// An upper bound of every depth the kernels compute at a covered sample: there every E_i >= 0
// and they sum to area2, so sum dw_i E_i <= max dw * area2; the float evaluation adds at most
// (1 + 2^-24)^4 relative and 2^-148 absolute (subnormals). Rounded up to float.
float depth_bound(const TriangleSetup& t) {
  const double max_weight = std::max({t.depth_weight[0], t.depth_weight[1], t.depth_weight[2]});
  const double bound = max_weight * static_cast<double>(t.area2) * (1.0 + 0x1p-18) + 0x1p-125;
  float f = static_cast<float>(bound);
  if (static_cast<double>(f) < bound) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

TileGrid make_tile_grid(int width, int height, int subpixel_bits) {
  TileGrid g;
  g.width = width;
  g.height = height;
  g.columns = (width + binned::kTileSize - 1) / binned::kTileSize;
  g.rows = (height + binned::kTileSize - 1) / binned::kTileSize;
  g.subpixel_bits = subpixel_bits;
  return g;
}

binned::Triangle make_record(const TriangleSetup& t, std::uint32_t id, const TileGrid& grid) {
  binned::Triangle r{};
  const std::uint8_t tier = tier_of(t, grid.subpixel_bits);
  const std::int64_t sx = static_cast<std::int64_t>(2 * t.min_x + 1 - grid.width) << (grid.subpixel_bits - 1);
  const std::int64_t sy = static_cast<std::int64_t>(2 * t.min_y + 1 - grid.height) << (grid.subpixel_bits - 1);
  for (int i = 0; i < 3; ++i) {
    if (tier == binned::kTier32) {  // every value below fits int32 (tier_of)
      r.head[i] = static_cast<std::int32_t>(t.edge(i, sx, sy));
      r.head[3 + i] = static_cast<std::int32_t>(t.a[i]);
      r.head[6 + i] = static_cast<std::int32_t>(t.b[i]);
    } else {  // snapped coordinates lie within +-2^29 (raster/fixed_point.hpp)
      r.head[i] = static_cast<std::int32_t>(t.vertex[i].x);
      r.head[3 + i] = static_cast<std::int32_t>(t.vertex[i].y);
    }
    r.dw[i] = t.depth_weight[i];
  }
  r.z_bound = depth_bound(t);
  if (tier == binned::kTier32 && t.max_x - t.min_x <= 1 && t.max_y - t.min_y <= 1) {
    // A point record: the reference's coverage and depth of the (at most) 2 x 2 samples.
    std::int32_t covered = 0;
    for (int k = 0; k < 4; ++k) {
      r.head[k] = 0;
      const int x = t.min_x + k % 2, y = t.min_y + k / 2;
      if (x > t.max_x || y > t.max_y) continue;
      const std::int64_t px = sx + (k % 2) * (std::int64_t{1} << grid.subpixel_bits);
      const std::int64_t py = sy + (k / 2) * (std::int64_t{1} << grid.subpixel_bits);
      const std::int64_t e0 = t.edge(0, px, py), e1 = t.edge(1, px, py), e2 = t.edge(2, px, py);
      if (!t.covers(e0, e1, e2)) continue;
      const float depth = t.inv_w_at(e0, e1, e2);
      std::memcpy(&r.head[k], &depth, sizeof depth);
      covered |= 1 << k;
    }
    r.head[4] = covered;
    r.z_bound = -1.0f;
  }
  r.id = id;
  r.min_x_tier = static_cast<std::uint16_t>(t.min_x | tier << binned::kTierShift);
  r.max_x = static_cast<std::uint16_t>(t.max_x);
  r.min_y = static_cast<std::uint16_t>(t.min_y);
  r.max_y = static_cast<std::uint16_t>(t.max_y);
  return r;
}

}  // namespace sightline::raster
