#include "raster/binning_p.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "mesh/error.hpp"

namespace sightline::raster {
namespace {

// The kernels' lanes for t (binned::Tier). Inside a block that survives the trivial reject of
// tile_loop_p.hpp, every edge has max >= bias and min <= area2 over the block, and its values
// span at most R = (|a| + |b|) * 7 * step across the block's 8 x 8 samples; so every value the
// kernels compute there lies in [-R, area2 + R]. When area2 + R < 2^31 the kernels may use int32
// lanes, when it is < 2^53 doubles hold every value exactly, else they need int64.
std::uint8_t tier_of(const binned::Triangle& t, int subpixel_bits) {
  std::int64_t span = 0;
  for (int i = 0; i < 3; ++i)
    span = std::max(span, std::int64_t{std::abs(t.a[i])} + std::int64_t{std::abs(t.b[i])});
  const std::int64_t range = span * (binned::kBlockSize - 1) * (std::int64_t{1} << subpixel_bits);  // <= 2^53.8
  const std::int64_t reach = t.area2 + range;                                                          // <= 2^62
  if (reach < (std::int64_t{1} << 31)) return binned::kTier32;
  if (reach < (std::int64_t{1} << 53)) return binned::kTier53;
  return binned::kTier64;
}

// An upper bound of every depth the kernels compute at a covered sample: there every E_i >= 0
// and they sum to area2, so sum dw_i E_i <= max dw * area2; the float evaluation adds at most
// (1 + 2^-24)^4 relative and 2^-148 absolute (subnormals). Rounded up to float.
float depth_bound(const binned::Triangle& t) {
  const double max_weight = std::max({t.dw[0], t.dw[1], t.dw[2]});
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

binned::Triangle make_record(const TriangleSetup& t, std::uint32_t id, int subpixel_bits) {
  binned::Triangle r{};
  for (int i = 0; i < 3; ++i) {
    // Snapped coordinates lie within +-2^29 (raster/fixed_point.hpp), so |a|, |b| <= 2^30.
    SL_DCHECK(std::abs(t.a[i]) <= (std::int64_t{1} << 30) && std::abs(t.b[i]) <= (std::int64_t{1} << 30));
    r.a[i] = static_cast<std::int32_t>(t.a[i]);
    r.b[i] = static_cast<std::int32_t>(t.b[i]);
    r.c[i] = t.c[i];
    r.dw[i] = t.depth_weight[i];
    r.bias = static_cast<std::uint8_t>(r.bias | (t.bias[i] << i));
  }
  r.area2 = t.area2;
  r.id = id;
  r.min_x = static_cast<std::uint16_t>(t.min_x);
  r.max_x = static_cast<std::uint16_t>(t.max_x);
  r.min_y = static_cast<std::uint16_t>(t.min_y);
  r.max_y = static_cast<std::uint16_t>(t.max_y);
  r.tier = tier_of(r, subpixel_bits);
  r.z_bound = depth_bound(r);
  return r;
}

bool may_cover_rect(const binned::Triangle& t, int x0, int y0, int x1, int y1, const TileGrid& grid) {
  const int s = grid.subpixel_bits;
  const std::int64_t step = std::int64_t{1} << s;
  const std::int64_t sx = static_cast<std::int64_t>(2 * x0 + 1 - grid.width) << (s - 1);  // sample_x
  const std::int64_t sy = static_cast<std::int64_t>(2 * y0 + 1 - grid.height) << (s - 1);
  for (int i = 0; i < 3; ++i) {
    const std::int64_t e = t.a[i] * sx + t.b[i] * sy + t.c[i];
    const std::int64_t ex = t.a[i] * step * (x1 - x0), ey = t.b[i] * step * (y1 - y0);
    const std::int64_t lo = e + std::min<std::int64_t>(ex, 0) + std::min<std::int64_t>(ey, 0);
    const std::int64_t hi = e + std::max<std::int64_t>(ex, 0) + std::max<std::int64_t>(ey, 0);
    if (hi < ((t.bias >> i) & 1) || lo > t.area2) return false;
  }
  return true;
}

}  // namespace sightline::raster
