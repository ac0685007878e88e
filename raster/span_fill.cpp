#include "raster/span_fill.hpp"

#include <algorithm>
#include <bit>
#include <climits>
#include <vector>

#include "core/invariant.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sightline::raster {
namespace {

// Row scans: the first index, scanning right (or left), whose pixel equals (kEqual) or differs
// from (!kEqual) `value`. SSE2 compares one 16-byte vector per step and finds the lane from the
// comparison's bit mask.
#if defined(__SSE2__)
template <class T>
struct Vector;

template <>
struct Vector<Rgba8> {
  static constexpr int kLanes = 4;
  static __m128i splat(Rgba8 v) { return _mm_set1_epi32(std::bit_cast<int>(v)); }
  static unsigned equal_mask(const Rgba8* p, __m128i splat) {
    const __m128i eq = _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), splat);
    return static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(eq)));
  }
};

template <>
struct Vector<std::uint8_t> {
  static constexpr int kLanes = 16;
  static __m128i splat(std::uint8_t v) { return _mm_set1_epi8(static_cast<char>(v)); }
  static unsigned equal_mask(const std::uint8_t* p, __m128i splat) {
    const __m128i eq = _mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), splat);
    return static_cast<unsigned>(_mm_movemask_epi8(eq));
  }
};

// The hit bits of four consecutive vectors from p, lane k of vector j at bit j * kLanes + k.
template <bool kEqual, class V, class T>
std::uint64_t four_masks(const T* p, __m128i splat) {
  constexpr int L = V::kLanes;
  const std::uint64_t equal = std::uint64_t{V::equal_mask(p, splat)} | std::uint64_t{V::equal_mask(p + L, splat)} << L |
                              std::uint64_t{V::equal_mask(p + 2 * L, splat)} << (2 * L) |
                              std::uint64_t{V::equal_mask(p + 3 * L, splat)} << (3 * L);
  constexpr std::uint64_t kAll = 4 * L == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << (4 * L)) - 1;
  return kEqual ? equal : ~equal & kAll;
}
#endif

// First i in [begin, end) with (row[i] == value) == kEqual, else end.
template <bool kEqual, class T>
int scan_right(const T* row, int begin, int end, T value) {
  int i = begin;
#if defined(__SSE2__)
  using V = Vector<T>;
  constexpr unsigned kAll = (1u << V::kLanes) - 1;
  const __m128i splat = V::splat(value);
  for (; i + 4 * V::kLanes <= end; i += 4 * V::kLanes) {  // 64 bytes per test on long runs
    const std::uint64_t hits = four_masks<kEqual, V>(row + i, splat);
    if (hits) return i + static_cast<int>(std::countr_zero(hits));
  }
  for (; i + V::kLanes <= end; i += V::kLanes) {
    const unsigned equal = V::equal_mask(row + i, splat);
    const unsigned hits = kEqual ? equal : ~equal & kAll;
    if (hits) return i + static_cast<int>(std::countr_zero(hits));
  }
#endif
  for (; i < end; ++i)
    if ((row[i] == value) == kEqual) return i;
  return end;
}

// Largest i in (end, begin] with (row[i] == value) == kEqual, else end (end < begin).
template <bool kEqual, class T>
int scan_left(const T* row, int begin, int end, T value) {
  int i = begin;
#if defined(__SSE2__)
  using V = Vector<T>;
  constexpr unsigned kAll = (1u << V::kLanes) - 1;
  const __m128i splat = V::splat(value);
  for (; i - 4 * V::kLanes >= end; i -= 4 * V::kLanes) {  // lanes i - 4 kLanes + 1 .. i
    const std::uint64_t hits = four_masks<kEqual, V>(row + i - 4 * V::kLanes + 1, splat);
    if (hits) return i - 4 * V::kLanes + static_cast<int>(std::bit_width(hits));
  }
  for (; i - V::kLanes >= end; i -= V::kLanes) {  // lanes i - kLanes + 1 .. i
    const unsigned equal = V::equal_mask(row + i - V::kLanes + 1, splat);
    const unsigned hits = kEqual ? equal : ~equal & kAll;
    if (hits) return i - V::kLanes + std::bit_width(hits);  // the highest lane set
  }
#endif
  for (; i > end; --i)
    if ((row[i] == value) == kEqual) return i;
  return end;
}

// Scan row y over [lo, hi]. Row y - dy is already filled over [lo + grow, hi - grow] (grow = 1
// for 8-connectivity), so a span found here need not look back there; dy == 0 marks the seed.
struct ScanRange {
  int y, lo, hi, dy;
};

void include_span(FillStats& stats, int y, int first, int last) {
  stats.pixels += static_cast<std::uint64_t>(last - first + 1);
  ++stats.spans;
  stats.min_x = std::min(stats.min_x, first);
  stats.max_x = std::max(stats.max_x, last);
  stats.min_y = std::min(stats.min_y, y);
  stats.max_y = std::max(stats.max_y, y);
}

// Recolours the connected region of pixels equal to the seed's value with `to`.
template <class T>
FillStats fill_region(T* data, int width, int height, int seed_x, int seed_y, T to, Connectivity connectivity) {
  FillStats stats;
  if (seed_x < 0 || seed_y < 0 || seed_x >= width || seed_y >= height) return stats;
  const std::size_t row_size = static_cast<std::size_t>(width);
  const T from = data[static_cast<std::size_t>(seed_y) * row_size + static_cast<std::size_t>(seed_x)];
  if (from == to) return stats;  // nothing would change (and filled pixels must stop matching)
  stats.min_x = stats.min_y = INT_MAX;
  stats.max_x = stats.max_y = INT_MIN;
  const int grow = connectivity == Connectivity::Eight ? 1 : 0;  // diagonal neighbours

  std::vector<ScanRange> stack{{seed_y, seed_x, seed_x, 0}};
  const auto push = [&](int y, int lo, int hi, int dy) {
    lo = std::max(lo, 0);
    hi = std::min(hi, width - 1);
    if (lo > hi) return;
    stack.push_back({y, lo, hi, dy});
    ++stats.pushes;
  };
  stats.pushes = stats.max_stack = 1;
  while (!stack.empty()) {
    const ScanRange range = stack.back();
    stack.pop_back();
    T* row = data + static_cast<std::size_t>(range.y) * row_size;
    for (int x = range.lo; x <= range.hi;) {
      // Find the next region pixel in the range and extend it to its whole span.
      x = scan_right<true>(row, x, range.hi + 1, from);
      if (x > range.hi) break;
      // Left of x inside the range was just scanned and is not `from`; only at lo can it extend.
      const int first = x == range.lo ? scan_left<false>(row, x - 1, -1, from) + 1 : x;
      const int last = scan_right<false>(row, x + 1, width, from) - 1;
      std::fill(row + first, row + last + 1, to);
      include_span(stats, range.y, first, last);

      // Onward: the whole neighbourhood in the next row. Back: only where the span reaches past
      // what is known filled in the row it came from (Heckbert's leaks).
      const int lo = first - grow, hi = last + grow;
      if (range.dy == 0) {
        if (range.y > 0) push(range.y - 1, lo, hi, -1);
        if (range.y + 1 < height) push(range.y + 1, lo, hi, 1);
      } else {
        const int next = range.y + range.dy, back = range.y - range.dy;
        if (next >= 0 && next < height) push(next, lo, hi, range.dy);
        const int filled_lo = range.lo + grow, filled_hi = range.hi - grow;
        if (lo < filled_lo) push(back, lo, filled_lo - 1, -range.dy);
        if (hi > filled_hi) push(back, filled_hi + 1, hi, -range.dy);
      }
      stats.max_stack = std::max<std::uint64_t>(stats.max_stack, stack.size());
      x = last + 2;  // last + 1 is not `from`
    }
  }
  return stats;
}

}  // namespace

FillStats flood_fill(Canvas& canvas, int seed_x, int seed_y, Rgba8 color, Connectivity connectivity) {
  return fill_region(canvas.pixels.data(), canvas.width, canvas.height, seed_x, seed_y, color, connectivity);
}

FillStats flood_fill(std::span<std::uint8_t> mask, int width, int height, int seed_x, int seed_y, std::uint8_t value,
                     Connectivity connectivity) {
  SL_CHECK(mask.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  return fill_region(mask.data(), width, height, seed_x, seed_y, value, connectivity);
}

FillStats boundary_fill(Canvas& canvas, int seed_x, int seed_y, Rgba8 color, Rgba8 boundary,
                        Connectivity connectivity) {
  if (!canvas.contains(seed_x, seed_y) || canvas.at(seed_x, seed_y) == boundary) return {};
  // The region is that of "not boundary" in a byte mask: 1 = passable, 0 = boundary, 2 = reached.
  const auto boundary_bits = std::bit_cast<std::uint32_t>(boundary);
  std::vector<std::uint8_t> mask(canvas.pixels.size());
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = std::bit_cast<std::uint32_t>(canvas.pixels[i]) != boundary_bits ? 1 : 0;
  const FillStats stats = fill_region<std::uint8_t>(mask.data(), canvas.width, canvas.height, seed_x, seed_y, 2,
                                                    connectivity);
  for (int y = stats.min_y; y <= stats.max_y; ++y)
    for (int x = stats.min_x; x <= stats.max_x; ++x)
      if (mask[canvas.index(x, y)] == 2) canvas.at(x, y) = color;
  return stats;
}

}  // namespace sightline::raster
