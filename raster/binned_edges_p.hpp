// The edge functions of a binned triangle (binned_triangle_p.hpp), decoded from its record
// exactly as setup_triangle computes them (raster/triangle_setup.cpp). In an anonymous
// namespace: included by translation units with different instruction-set flags.
#pragma once

#include <cstdint>

#include "raster/binned_triangle_p.hpp"

namespace sightline::raster::binned {
namespace {

struct Edges {
  std::int64_t e_first[3];   // E_i at the sample of pixel (min_x, min_y)
  std::int64_t area2;        // E_0 + E_1 + E_2 at every sample, > 0
  std::int32_t a[3], b[3];   // |a|, |b| <= 2^30
  float dw[3];
  float z_bound;
  std::uint32_t id;
  int min_x, max_x, min_y, max_y;
  std::uint8_t bias;         // bit i: bias of edge i (0 on top and left edges, else 1)
  std::uint8_t tier;
};

// Top edge (horizontal, interior below: a == 0, b > 0) or left edge (going up: a > 0): bias 0.
inline std::uint8_t bias_of(const std::int32_t a[3], const std::int32_t b[3]) {
  std::uint8_t bias = 0;
  for (int i = 0; i < 3; ++i) {
    const bool top_left = (a[i] == 0 && b[i] > 0) || a[i] > 0;
    bias = static_cast<std::uint8_t>(bias | (top_left ? 0 : 1) << i);
  }
  return bias;
}

// Fixed-point coordinate of the centre of pixel p on an axis of `size` pixels (fixed_point.hpp).
inline std::int64_t sample_coordinate(int pixel, int size, int subpixel_bits) {
  return static_cast<std::int64_t>(2 * pixel + 1 - size) * (std::int64_t{1} << (subpixel_bits - 1));
}

inline Edges expand(const Triangle& t, int width, int height, int subpixel_bits) {
  Edges e;
  e.tier = static_cast<std::uint8_t>(t.min_x_tier >> kTierShift);
  e.min_x = t.min_x_tier & kMinXMask;
  e.max_x = t.max_x;
  e.min_y = t.min_y;
  e.max_y = t.max_y;
  if (e.tier == kTier32) {
    for (int i = 0; i < 3; ++i) {
      e.e_first[i] = t.head[i];
      e.a[i] = t.head[3 + i];
      e.b[i] = t.head[6 + i];
    }
  } else {
    const std::int32_t* x = t.head;
    const std::int32_t* y = t.head + 3;
    const std::int64_t sx = sample_coordinate(e.min_x, width, subpixel_bits);
    const std::int64_t sy = sample_coordinate(e.min_y, height, subpixel_bits);
    for (int i = 0; i < 3; ++i) {
      const int from = i == 2 ? 0 : i + 1, to = i == 0 ? 2 : i - 1;
      const std::int32_t dx = x[to] - x[from], dy = y[to] - y[from];  // within +-2^30
      e.a[i] = -dy;
      e.b[i] = dx;
      const std::int64_t c = std::int64_t{dy} * x[from] - std::int64_t{dx} * y[from];
      e.e_first[i] = e.a[i] * sx + e.b[i] * sy + c;  // |.| <= 2^61
    }
  }
  e.area2 = e.e_first[0] + e.e_first[1] + e.e_first[2];  // the edge functions sum to area2 everywhere
  e.bias = bias_of(e.a, e.b);
  for (int i = 0; i < 3; ++i) e.dw[i] = t.dw[i];
  e.z_bound = t.z_bound;
  e.id = t.id;
  return e;
}

}  // namespace
}  // namespace sightline::raster::binned
