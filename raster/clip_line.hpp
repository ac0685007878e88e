// Clipping a line segment to an upright rectangle: Cohen-Sutherland (outcodes, trivial accept
// and reject; Sproull & Sutherland 1968) and Liang-Barsky (parametric; Liang & Barsky 1984).
//
// The window is closed: a point on its border is inside, so a segment touching it at a corner
// keeps that one point. A pixel window [xmin, xmax] x [ymin, ymax] (inclusive, raster/canvas.hpp)
// is the same rectangle with pixels as points. Both functions return the kept part with its
// direction preserved (from lies towards a, to towards b), or nullopt when nothing is kept.
//
// Precision. Both compute each crossing from the original endpoints (errors never compound) as
// a + (q * d) / p, with the coordinate on the crossed border set exactly. For integer inputs with
// |coordinate| <= kExactClipCoordinate every decision is exact and each output coordinate is
// within a few ulps of the exact rational, far closer than any two distinct candidates, so
// nearest_pixel rounds it exactly; tests/raster/clip_line_test.cpp checks this against an exact
// rational clip.
#pragma once

#include <glm/vec2.hpp>
#include <optional>

#include "raster/canvas.hpp"
#include "raster/line_dda.hpp"

namespace sightline::raster {

struct ClipRect {
  double xmin = 0.0, ymin = 0.0, xmax = -1.0, ymax = -1.0;  // closed; empty when min > max
};

inline ClipRect to_clip_rect(const PixelRect& r) {
  return {static_cast<double>(r.xmin), static_cast<double>(r.ymin), static_cast<double>(r.xmax),
          static_cast<double>(r.ymax)};
}

inline constexpr double kExactClipCoordinate = 1 << 20;

struct ClippedSegment {
  glm::dvec2 from, to;
};

// Outcode bits (y down: top is ymin).
enum OutcodeBit : unsigned { kOutLeft = 1, kOutRight = 2, kOutTop = 4, kOutBottom = 8 };
unsigned clip_outcode(const glm::dvec2& p, const ClipRect& window);

// Both: nullopt for an empty window or a non-finite input.
std::optional<ClippedSegment> clip_line_cohen_sutherland(const glm::dvec2& a, const glm::dvec2& b,
                                                         const ClipRect& window);
std::optional<ClippedSegment> clip_line_liang_barsky(const glm::dvec2& a, const glm::dvec2& b,
                                                     const ClipRect& window);

// The pixel nearest p, ties to the smaller coordinate (the midpoint line's rule).
// Precondition: p within the int range.
inline glm::ivec2 nearest_pixel(const glm::dvec2& p) { return {round_half_down(p.x), round_half_down(p.y)}; }

}  // namespace sightline::raster
