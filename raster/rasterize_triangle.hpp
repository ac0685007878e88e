// The scalar rasterization loop: visits every pixel whose centre a set-up triangle covers, in
// row-major order, with the exact edge-function values there. The reference z-buffer, the BSP
// painter and the coverage tests all walk triangles through this one loop.
#pragma once

#include <cstdint>

#include "raster/fixed_point.hpp"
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

}  // namespace sightline::raster
