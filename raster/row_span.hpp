// The exact run of pixels a set-up triangle covers on one pixel row, in closed form.
//
// Along a row the edge functions are linear in the pixel index x: E_i(x) = alpha_i * x + beta_i
// with alpha_i = a_i * 2^S. Each inequality E_i(x) >= bias_i bounds x on one side, so the covered
// pixels are one interval, found with integer floor/ceil divisions: exactly the pixels that
// for_each_covered_pixel visits on that row (same fill rule, same snapping).
#pragma once

#include <cstdint>

#include "raster/fixed_point.hpp"
#include "raster/triangle_setup.hpp"

namespace sightline::raster {

inline std::int64_t floor_div(std::int64_t n, std::int64_t d) {  // d > 0
  const std::int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}
inline std::int64_t ceil_div(std::int64_t n, std::int64_t d) {  // d > 0
  const std::int64_t q = n / d;
  return (n % d != 0 && n > 0) ? q + 1 : q;
}

// Covered pixels [x0, x1] of row y (within the triangle's pixel bounds); false when none.
inline bool row_span(const TriangleSetup& t, const ScreenMapping& m, int y, int& x0, int& x1) {
  if (y < t.min_y || y > t.max_y) return false;
  std::int64_t lo = t.min_x, hi = t.max_x;
  const std::int64_t py = sample_y(y, m);
  const std::int64_t px_origin = sample_x(0, m);  // sample of pixel 0
  for (int i = 0; i < 3; ++i) {
    const std::int64_t alpha = t.a[i] * (std::int64_t{1} << m.subpixel_bits);
    const std::int64_t beta = t.a[i] * px_origin + t.b[i] * py + t.c[i];
    const std::int64_t need = t.bias[i] - beta;  // alpha * x >= need
    if (alpha > 0) {
      lo = std::max(lo, ceil_div(need, alpha));
    } else if (alpha < 0) {
      hi = std::min(hi, floor_div(-need, -alpha));
    } else if (need > 0) {
      return false;
    }
    if (lo > hi) return false;
  }
  x0 = static_cast<int>(lo);
  x1 = static_cast<int>(hi);
  return true;
}

}  // namespace sightline::raster
