// Helpers for rasterizer tests: triangles given directly in pixel coordinates.
#pragma once

#include <array>
#include <vector>

#include "raster/fixed_point.hpp"
#include "raster/rasterize_triangle.hpp"
#include "raster/triangle_setup.hpp"

namespace sightline::raster::testing {

// A clip-space point (w = 1) that lands on screen position (sx, sy) in pixels from the top-left
// corner (y down). Exact when the image sides are powers of two and sx, sy are dyadic.
inline ClipPoint at_pixel(double sx, double sy, const ScreenMapping& m, double w = 1.0) {
  return {(2.0 * sx / m.width - 1.0) * w, (1.0 - 2.0 * sy / m.height) * w, w};
}

// Adds one to counts[pixel] for every sample the triangle covers.
inline void count_coverage(const std::array<ClipPoint, 3>& tri, const ScreenMapping& m, std::vector<int>& counts) {
  TriangleSetup setup;
  if (!setup_triangle(tri, m, setup)) return;
  for_each_covered_pixel(setup, m, [&](int x, int y, std::int64_t, std::int64_t, std::int64_t) {
    ++counts[static_cast<std::size_t>(y) * m.width + x];
  });
}

}  // namespace sightline::raster::testing
