// Exact integer helpers for the 2D raster setup code: a 128-bit integer for products of two
// 64-bit coordinates, and floor/ceil division (C++ division truncates towards zero).
// Private to raster/: used once per line, edge or circle, never per pixel.
#pragma once

#include <cstdint>

namespace sightline::raster::detail {

__extension__ typedef __int128 Int128;  // GCC/Clang; __extension__ silences -Wpedantic

// floor(n / d) and ceil(n / d) for d != 0.
template <class I>
constexpr I floor_div(I n, I d) {
  const I q = n / d;
  return (n % d != 0 && ((n < 0) != (d < 0))) ? q - 1 : q;
}
template <class I>
constexpr I ceil_div(I n, I d) {
  const I q = n / d;
  return (n % d != 0 && ((n < 0) == (d < 0))) ? q + 1 : q;
}

// n - d * floor(n / d): in [0, d) for d > 0.
template <class I>
constexpr I floor_mod(I n, I d) {
  return n - d * floor_div(n, d);
}

}  // namespace sightline::raster::detail
