#include "raster/line_dda.hpp"

namespace sightline::raster {
namespace {

template <class Real>
std::size_t draw(Canvas& canvas, int x0, int y0, int x1, int y1, Rgba8 color) {
  std::size_t written = 0;
  for_each_dda_line_pixel<Real>(x0, y0, x1, y1, [&](int x, int y) {
    if (!canvas.contains(x, y)) return;
    canvas.at(x, y) = color;
    ++written;
  });
  return written;
}

}  // namespace

std::size_t draw_line_dda(Canvas& canvas, int x0, int y0, int x1, int y1, Rgba8 color, DdaPrecision precision) {
  return precision == DdaPrecision::Float32 ? draw<float>(canvas, x0, y0, x1, y1, color)
                                            : draw<double>(canvas, x0, y0, x1, y1, color);
}

}  // namespace sightline::raster
