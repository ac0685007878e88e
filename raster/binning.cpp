#include "raster/binning_p.hpp"


#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "mesh/error.hpp"
#include "raster/binned_edges_p.hpp"

namespace sightline::raster {
namespace {

// The kernels' lanes for t (binned::Tier). Every block the tile loop visits holds a sample Q of
// t's pixel bounds, which lie inside the bounding box of its vertices (width bw, height bh); as
// E_i(Q) = a_i (Q.x - x_from) + b_i (Q.y - y_from) with the vertex `from` in the box,
// |E_i(Q)| <= |a_i| bw + |b_i| bh. Every lane of the block is within 7 pixels of Q in x and y,
// so |E_i| <= |a_i| (bw + 7 step) + |b_i| (bh + 7 step) =: reach_i there. With reach = max_i
// reach_i: int32 lanes are exact when reach < 2^31, doubles when reach < 2^53, else the kernels
// need int64 (|E| < 2^62 for every sample within the guard band). setup_lanes_impl_p.hpp
// computes the same bound.
std::uint8_t tier_of(const binned::Triangle& t, const binned::Edges& e, int subpixel_bits) {
  const std::int64_t pad = 7 * (std::int64_t{1} << subpixel_bits);
  const std::int64_t bw = std::max({t.x[0], t.x[1], t.x[2]}) - std::min({t.x[0], t.x[1], t.x[2]}) + pad;
  const std::int64_t bh = std::max({t.y[0], t.y[1], t.y[2]}) - std::min({t.y[0], t.y[1], t.y[2]}) + pad;
  std::int64_t reach = 0;
  for (int i = 0; i < 3; ++i)  // each term <= 2^30 (2^30 + 2^19)
    reach = std::max(reach, std::int64_t{std::abs(e.a[i])} * bw + std::int64_t{std::abs(e.b[i])} * bh);
  if (reach < (std::int64_t{1} << 31)) return binned::kTier32;
  if (reach < (std::int64_t{1} << 53)) return binned::kTier53;
  return binned::kTier64;
}

// An upper bound of every depth the kernels compute at a covered sample: there every E_i >= 0
// and they sum to area2, so sum dw_i E_i <= max dw * area2; the float evaluation adds at most
// (1 + 2^-24)^4 relative and 2^-148 absolute (subnormals). Rounded up to float.
float depth_bound(const binned::Triangle& t, const binned::Edges& e) {
  const double max_weight = std::max({t.dw[0], t.dw[1], t.dw[2]});
  const double bound = max_weight * static_cast<double>(e.area2) * (1.0 + 0x1p-18) + 0x1p-125;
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

binned::Triangle make_record(const TriangleSetup& t, std::uint32_t id, int subpixel_bits) {
  binned::Triangle r{};
  for (int i = 0; i < 3; ++i) {
    // Snapped coordinates lie within +-2^29 (raster/fixed_point.hpp).
    SL_DCHECK(std::abs(t.vertex[i].x) <= (std::int64_t{1} << 29) && std::abs(t.vertex[i].y) <= (std::int64_t{1} << 29));
    r.x[i] = static_cast<std::int32_t>(t.vertex[i].x);
    r.y[i] = static_cast<std::int32_t>(t.vertex[i].y);
    r.dw[i] = t.depth_weight[i];
  }
  r.id = id;
  r.min_x = static_cast<std::uint16_t>(t.min_x);
  r.max_x = static_cast<std::uint16_t>(t.max_x);
  r.min_y = static_cast<std::uint16_t>(t.min_y);
  r.max_y = static_cast<std::uint16_t>(t.max_y);
  finish_record(r, subpixel_bits);
  return r;
}

void finish_record(binned::Triangle& r, int subpixel_bits) {
  const binned::Edges e = binned::expand(r);
  r.tier = tier_of(r, e, subpixel_bits);
  r.z_bound = depth_bound(r, e);
}

}  // namespace sightline::raster
