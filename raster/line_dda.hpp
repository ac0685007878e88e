// The digital differential analyser (DDA) line: floating-point increments, for comparison with
// the exact midpoint line (raster/line_midpoint.hpp).
//
// steps = max(|dx|, |dy|); the position starts at the first endpoint and advances by
// (dx / steps, dy / steps) per step, accumulated in floating point (float32 as in the classic
// formulation, or float64); each step plots the nearest pixel, ties to the smaller coordinate
// (the midpoint line's tie rule). Both endpoints are plotted and every major coordinate gets one
// pixel, but accumulated rounding makes the minor coordinate drift from the exact line on long
// lines; bench/raster2d_bench.cpp counts the pixels where it differs from the midpoint line.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "raster/canvas.hpp"

namespace sightline::raster {

enum class DdaPrecision { Float32, Float64 };

// Nearest integer, ties towards -inf (so 2.5 -> 2 and -2.5 -> -3).
template <class Real>
int round_half_down(Real value) {
  return static_cast<int>(std::ceil(value - Real(0.5)));
}

// plot(x, y) for each step of the DDA line from (x0, y0) to (x1, y1), in order.
template <class Real, class Plot>
void for_each_dda_line_pixel(int x0, int y0, int x1, int y1, Plot&& plot) {
  const std::int64_t dx = std::int64_t{x1} - x0, dy = std::int64_t{y1} - y0;
  const std::int64_t steps = std::max(std::llabs(dx), std::llabs(dy));
  if (steps == 0) {
    plot(x0, y0);
    return;
  }
  const Real x_step = static_cast<Real>(dx) / static_cast<Real>(steps);
  const Real y_step = static_cast<Real>(dy) / static_cast<Real>(steps);
  Real x = static_cast<Real>(x0), y = static_cast<Real>(y0);
  for (std::int64_t k = 0; k <= steps; ++k, x += x_step, y += y_step) plot(round_half_down(x), round_half_down(y));
}

// Draws the DDA line into the canvas (pixels off the canvas are skipped one by one). Returns the
// number of pixels written.
std::size_t draw_line_dda(Canvas& canvas, int x0, int y0, int x1, int y1, Rgba8 color,
                          DdaPrecision precision = DdaPrecision::Float32);

}  // namespace sightline::raster
