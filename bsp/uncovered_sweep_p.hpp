// The front-to-back sweep shared by the exact area methods: each pixel of a band keeps what is
// still uncovered of its square as convex pieces (raster/convex_pieces.hpp), and each fragment,
// in order, takes from every piece its intersection (that part of the fragment is visible) and
// leaves the difference. Callers decide what a visible part adds up to (a filtered colour in
// bsp/exact_coverage.cpp, a triangle's area in bsp/visible_area.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "bsp/screen_fragments_p.hpp"
#include "raster/convex_pieces.hpp"

namespace sightline::bsp {

// Parts of a pixel smaller than this (in pixel^2) are rounding slivers along shared edges.
inline constexpr double kMinArea = 1e-15;

struct SweepCounters {
  std::uint64_t pixel_visits = 0, visible_parts = 0, max_pieces = 0;
  std::uint64_t clip_edges = 0;  // sum over subtract_convex calls of the polygon's edge count
};

// What a pixel ended with: untouched (no fragment reached it), or the pieces still uncovered and
// whether one fragment covered the whole square.
struct PixelRemainder {
  bool untouched = true;
  bool single_full = false;
  const std::vector<raster::ConvexPiece>* pieces = nullptr;
};

// True when the unit square [0, 1]^2 lies inside the convex polygon p (positive orientation).
inline bool square_inside(const glm::dvec2* p, std::size_t m) {
  for (std::size_t i = 0; i < m; ++i) {
    const glm::dvec2 a = p[i], d = p[(i + 1) % m] - a;
    for (const glm::dvec2 c : {glm::dvec2{0, 0}, glm::dvec2{1, 0}, glm::dvec2{1, 1}, glm::dvec2{0, 1}})
      if (d.x * (c.y - a.y) - d.y * (c.x - a.x) < 0.0) return false;
  }
  return true;
}

// Sweeps rows [y0, y1) of a `width`-wide image with `polygons` (indices into fragments, front to
// back). Calls visible(k, x, y, part) for each visible part of polygons[k] in pixel (x, y): `part`
// in pixel-local coordinates, or null when the polygon covers the whole untouched square. Then
// calls remainder(x, y, PixelRemainder) for every pixel of the band in row order.
template <class Visible, class Remainder>
void sweep_uncovered(const ScreenFragments& fragments, const std::vector<std::uint32_t>& polygons, int y0, int y1,
                     int width, SweepCounters& counters, Visible&& visible, Remainder&& remainder) {
  const std::size_t w = static_cast<std::size_t>(width), rows = static_cast<std::size_t>(y1 - y0);
  enum : std::uint8_t { kUntouched, kPartial, kFull };
  std::vector<std::uint8_t> state(rows * w, kUntouched);
  std::vector<std::uint16_t> parts(rows * w, 0);
  std::vector<std::vector<raster::ConvexPiece>> pieces(rows * w);
  std::vector<raster::ConvexPiece> next;
  std::vector<glm::dvec2> local;
  // Front to back: each fragment takes what it overlaps of the pixels' uncovered pieces.
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const ScreenPolygon& poly = fragments.polygons[polygons[k]];
    const glm::dvec2* points = fragments.points.data() + poly.first;
    local.resize(poly.count);
    for (int y = std::max(y0, poly.y0); y <= std::min(y1 - 1, poly.y1); ++y)
      for (int x = poly.x0; x <= poly.x1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y - y0) * w + static_cast<std::size_t>(x);
        if (state[i] == kFull) continue;
        ++counters.pixel_visits;
        for (std::uint32_t c = 0; c < poly.count; ++c) local[c] = points[c] - glm::dvec2(x, y);  // pixel-local: small numbers
        if (state[i] == kUntouched) {
          if (square_inside(local.data(), poly.count)) {  // the common case inside a surface
            visible(k, x, y, nullptr);
            state[i] = kFull;
            parts[i] = 1;
            ++counters.visible_parts;
            continue;
          }
          pieces[i].assign(1, raster::square_piece(0.0, 0.0, 1.0));
          state[i] = kPartial;
        }
        next.clear();
        for (const raster::ConvexPiece& piece : pieces[i]) {
          counters.clip_edges += poly.count;
          const raster::ConvexPiece part = raster::subtract_convex(piece, local.data(), poly.count, kMinArea, next);
          if (part.n == 0) continue;
          visible(k, x, y, &part);
          parts[i] = static_cast<std::uint16_t>(std::min(parts[i] + 1, 65535));
          ++counters.visible_parts;
        }
        pieces[i].swap(next);
        counters.max_pieces = std::max<std::uint64_t>(counters.max_pieces, pieces[i].size());
        if (pieces[i].empty()) state[i] = kFull;
      }
  }
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y - y0) * w + static_cast<std::size_t>(x);
      remainder(x, y, PixelRemainder{state[i] == kUntouched, state[i] == kFull && parts[i] == 1, &pieces[i]});
    }
}

}  // namespace sightline::bsp
