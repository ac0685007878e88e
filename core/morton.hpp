// Morton (Z-order) codes: the bits of each coordinate spread to every third bit, so that points
// near each other in space get codes near each other (mostly) when the three are interleaved.
#pragma once

#include <cstdint>

namespace sightline {

// The 10 low bits of v spread to every third bit (a 30-bit code from three).
inline std::uint64_t spread_10_bits(std::uint64_t v) {
  v &= 0x3FF;
  v = (v | v << 16) & 0x030000FF;
  v = (v | v << 8) & 0x0300F00F;
  v = (v | v << 4) & 0x030C30C3;
  v = (v | v << 2) & 0x09249249;
  return v;
}

// The 21 low bits of v spread to every third bit (a 63-bit code from three).
inline std::uint64_t spread_21_bits(std::uint64_t v) {
  v &= 0x1FFFFF;
  v = (v | v << 32) & 0x1F00000000FFFFull;
  v = (v | v << 16) & 0x1F0000FF0000FFull;
  v = (v | v << 8) & 0x100F00F00F00F00Full;
  v = (v | v << 4) & 0x10C30C30C30C30C3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

// The code of (x, y, z), each of 10 bits.
inline std::uint64_t morton_30(std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  return spread_10_bits(x) | spread_10_bits(y) << 1 | spread_10_bits(z) << 2;
}

}  // namespace sightline
