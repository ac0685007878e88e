// The edge functions of a binned triangle, expanded from its snapped vertices exactly as
// setup_triangle computes them (raster/triangle_setup.cpp). In an anonymous namespace: included
// by translation units with different instruction-set flags (see binned_triangle_p.hpp).
#pragma once

#include <cstdint>

#include "raster/binned_triangle_p.hpp"

namespace sightline::raster::binned {
namespace {

struct Edges {
  std::int64_t c[3];
  std::int64_t area2;        // E_0 + E_1 + E_2 at every sample (= c_0 + c_1 + c_2), > 0
  std::int32_t a[3], b[3];   // |a|, |b| <= 2^30
  float dw[3];
  float z_bound;
  std::uint32_t id;
  std::uint8_t bias;         // bit i: bias of edge i (0 on top and left edges, else 1)
  std::uint8_t tier;
};

inline Edges expand(const Triangle& t) {
  Edges e;
  e.bias = 0;
  for (int i = 0; i < 3; ++i) {
    const int from = i == 2 ? 0 : i + 1, to = i == 0 ? 2 : i - 1;
    const std::int32_t dx = t.x[to] - t.x[from], dy = t.y[to] - t.y[from];
    e.a[i] = -dy;
    e.b[i] = dx;
    e.c[i] = std::int64_t{dy} * t.x[from] - std::int64_t{dx} * t.y[from];
    const bool top_left = (dy == 0 && dx > 0) || dy < 0;
    e.bias = static_cast<std::uint8_t>(e.bias | (top_left ? 0 : 1) << i);
    e.dw[i] = t.dw[i];
  }
  e.area2 = e.c[0] + e.c[1] + e.c[2];  // the edge functions sum to area2 everywhere, so at (0, 0)
  e.z_bound = t.z_bound;
  e.id = t.id;
  e.tier = t.tier;
  return e;
}

}  // namespace
}  // namespace sightline::raster::binned
