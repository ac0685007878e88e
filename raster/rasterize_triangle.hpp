// The scalar rasterization loop: visits every pixel whose centre a set-up triangle covers, in
// row-major order, with the exact edge-function values there. The reference z-buffer and the
// coverage tests walk triangles through this one loop; the BSP painter through
// for_each_covered_run, which visits the same pixels in the same order with the same values.
#pragma once

#include <cstdint>

#include "raster/fixed_point.hpp"
#include "raster/row_span.hpp"
#include "raster/triangle_setup.hpp"

namespace sightline::raster {

// visit(x, y, e0, e1, e2) is called for each covered pixel; e_i are the unbiased edge functions.
template <class Visit>
void for_each_covered_pixel(const TriangleSetup& t, const ScreenMapping& mapping, Visit&& visit) {
  const std::int64_t step = std::int64_t{1} << mapping.subpixel_bits;  // one pixel in fixed units
  const std::int64_t px0 = sample_x(t.min_x, mapping);
  for (int y = t.min_y; y <= t.max_y; ++y) {
    const std::int64_t py = sample_y(y, mapping);
    // Step along the row: E(x + 1) = E(x) + a * step, exact in integers.
    std::int64_t e0 = t.edge(0, px0, py), e1 = t.edge(1, px0, py), e2 = t.edge(2, px0, py);
    const std::int64_t s0 = t.a[0] * step, s1 = t.a[1] * step, s2 = t.a[2] * step;
    for (int x = t.min_x; x <= t.max_x; ++x, e0 += s0, e1 += s1, e2 += s2)
      if (t.covers(e0, e1, e2)) visit(x, y, e0, e1, e2);
  }
}

// for_each_covered_pixel's visits, each row's run of covered pixels found in closed form
// (row_span.hpp) rather than by testing every pixel of the bounding box: three divisions a row,
// which pays for itself on a triangle more than a few pixels wide (a needle's bounding box can
// be a million pixels for a few hundred covered).
template <class Visit>
void for_each_covered_run(const TriangleSetup& t, const ScreenMapping& mapping, Visit&& visit) {
  constexpr int kScanWidth = 16;  // narrower bounds: test every pixel
  if (t.max_x - t.min_x < kScanWidth) {
    for_each_covered_pixel(t, mapping, visit);
    return;
  }
  const std::int64_t step = std::int64_t{1} << mapping.subpixel_bits;
  const std::int64_t s0 = t.a[0] * step, s1 = t.a[1] * step, s2 = t.a[2] * step;
  for (int y = t.min_y; y <= t.max_y; ++y) {
    int x0 = 0, x1 = -1;
    if (!row_span(t, mapping, y, x0, x1)) continue;
    const std::int64_t px = sample_x(x0, mapping), py = sample_y(y, mapping);
    std::int64_t e0 = t.edge(0, px, py), e1 = t.edge(1, px, py), e2 = t.edge(2, px, py);
    for (int x = x0; x <= x1; ++x, e0 += s0, e1 += s1, e2 += s2) visit(x, y, e0, e1, e2);
  }
}

}  // namespace sightline::raster
