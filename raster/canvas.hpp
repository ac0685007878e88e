// The 2D canvas the classic raster algorithms draw into, and the pixel conventions they share.
//
// Pixels: integer (x, y) names a pixel, x right, y down, row 0 at the top; storage is row-major,
// index = y * width + x, one Rgba8 (raster/frame.hpp) per pixel. Algorithms on integer
// coordinates (lines, circles, fills, line clipping) treat pixel (x, y) as the point (x, y).
// Polygon vertices are continuous instead, with pixel (x, y) sampled at its centre
// (x + 0.5, y + 0.5), as the triangle rasterizer samples it. Every canvas kernel clips to the
// canvas itself: coordinates off the canvas are allowed and simply draw nothing there.
#pragma once

#include <cstddef>
#include <vector>

#include <sightline/frame.hpp>

namespace sightline::raster {

struct Canvas {
  int width = 0;
  int height = 0;
  std::vector<Rgba8> pixels;  // width * height, row-major

  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
  Rgba8& at(int x, int y) { return pixels[index(x, y)]; }
  const Rgba8& at(int x, int y) const { return pixels[index(x, y)]; }
};

// A width x height canvas filled with `background`. Precondition: width, height >= 0.
inline Canvas make_canvas(int width, int height, Rgba8 background) {
  Canvas canvas;
  canvas.width = width;
  canvas.height = height;
  canvas.pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), background);
  return canvas;
}

// An upright rectangle of pixels, bounds inclusive (the clipping window of raster/clip_line.hpp).
struct PixelRect {
  int xmin = 0, ymin = 0, xmax = -1, ymax = -1;

  bool empty() const { return xmin > xmax || ymin > ymax; }
  bool contains(int x, int y) const { return x >= xmin && x <= xmax && y >= ymin && y <= ymax; }
};

}  // namespace sightline::raster
