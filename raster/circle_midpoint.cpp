#include "raster/circle_midpoint.hpp"

#include <algorithm>

namespace sightline::raster {

std::size_t draw_circle(Canvas& canvas, int cx, int cy, int r, Rgba8 color) {
  // Wholly off the canvas: nothing to walk.
  if (std::int64_t{cx} + r < 0 || std::int64_t{cx} - r >= canvas.width || std::int64_t{cy} + r < 0 ||
      std::int64_t{cy} - r >= canvas.height)
    return 0;
  Rgba8* pixels = canvas.pixels.data();
  const std::size_t row = static_cast<std::size_t>(canvas.width);
  std::size_t written = 0;
  if (cx - r >= 0 && cy - r >= 0 && cx + r < canvas.width && cy + r < canvas.height) {
    // Wholly inside: no per-pixel test.
    for_each_circle_pixel(cx, cy, r, [&](int x, int y) {
      pixels[static_cast<std::size_t>(y) * row + static_cast<std::size_t>(x)] = color;
      ++written;
    });
    return written;
  }
  for_each_circle_pixel(cx, cy, r, [&](int x, int y) {
    if (!canvas.contains(x, y)) return;
    pixels[static_cast<std::size_t>(y) * row + static_cast<std::size_t>(x)] = color;
    ++written;
  });
  return written;
}

std::size_t fill_circle(Canvas& canvas, int cx, int cy, int r, Rgba8 color) {
  if (std::int64_t{cx} + r < 0 || std::int64_t{cx} - r >= canvas.width || std::int64_t{cy} + r < 0 ||
      std::int64_t{cy} - r >= canvas.height)
    return 0;
  std::size_t written = 0;
  for_each_disc_span(cx, cy, r, [&](int y, int x_first, int x_last) {
    if (y < 0 || y >= canvas.height) return;
    x_first = std::max(x_first, 0);
    x_last = std::min(x_last, canvas.width - 1);
    if (x_first > x_last) return;
    Rgba8* begin = &canvas.at(x_first, y);
    std::fill(begin, begin + (x_last - x_first + 1), color);
    written += static_cast<std::size_t>(x_last - x_first + 1);
  });
  return written;
}

}  // namespace sightline::raster
