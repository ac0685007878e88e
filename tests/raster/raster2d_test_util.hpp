// Shared helpers for the 2D raster tests: an exact 128-bit integer for the references, pixel sets.
#pragma once

#include <set>
#include <utility>

#include "raster/canvas.hpp"

namespace sightline::raster::testing {

__extension__ typedef __int128 Int128;  // -Wpedantic: a GCC/Clang extension, used by the exact references

using Pixel = std::pair<int, int>;

// floor(n / d) for d > 0.
inline Int128 floor_div_positive(Int128 n, Int128 d) {
  Int128 q = n / d;
  if (n % d != 0 && n < 0) --q;
  return q;
}

// The pixels of the canvas that have colour `ink`.
inline std::set<Pixel> pixels_of(const Canvas& canvas, Rgba8 ink) {
  std::set<Pixel> pixels;
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x)
      if (canvas.at(x, y) == ink) pixels.insert({x, y});
  return pixels;
}

}  // namespace sightline::raster::testing
