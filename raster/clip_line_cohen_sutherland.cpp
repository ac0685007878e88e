// Cohen-Sutherland line clipping: four-bit outcodes give trivial accept (both zero) and trivial
// reject (a common bit); otherwise an outside endpoint moves to the border named by one of its
// bits and the test repeats.
#include <cmath>

#include "raster/clip_line.hpp"

namespace sightline::raster {
namespace {

// Where the segment a -> b crosses the border named by `bit`, computed from a and b (not from an
// endpoint moved earlier) with the border coordinate exact.
glm::dvec2 border_crossing(const glm::dvec2& a, const glm::dvec2& b, unsigned bit, const ClipRect& w) {
  const glm::dvec2 d = b - a;
  if (bit & (kOutLeft | kOutRight)) {
    const double x = bit & kOutLeft ? w.xmin : w.xmax;
    return {x, a.y + ((x - a.x) * d.y) / d.x};  // d.x != 0: a and b are on opposite sides of x
  }
  const double y = bit & kOutTop ? w.ymin : w.ymax;
  return {a.x + ((y - a.y) * d.x) / d.y, y};
}

}  // namespace

unsigned clip_outcode(const glm::dvec2& p, const ClipRect& window) {
  unsigned code = 0;
  if (p.x < window.xmin) code |= kOutLeft;
  if (p.x > window.xmax) code |= kOutRight;
  if (p.y < window.ymin) code |= kOutTop;
  if (p.y > window.ymax) code |= kOutBottom;
  return code;
}

std::optional<ClippedSegment> clip_line_cohen_sutherland(const glm::dvec2& a, const glm::dvec2& b,
                                                         const ClipRect& window) {
  if (!(window.xmin <= window.xmax && window.ymin <= window.ymax)) return std::nullopt;
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return std::nullopt;
  glm::dvec2 p[2] = {a, b};
  unsigned code[2] = {clip_outcode(a, window), clip_outcode(b, window)};
  // In exact arithmetic each endpoint crosses at most one vertical and one horizontal border, so
  // four clips suffice; more can only come from rounding on a corner the segment grazes.
  for (int clips = 0; clips <= 4; ++clips) {
    if ((code[0] | code[1]) == 0) return ClippedSegment{p[0], p[1]};  // trivial accept
    if ((code[0] & code[1]) != 0) return std::nullopt;                // trivial reject
    const int e = code[0] != 0 ? 0 : 1;                             // an endpoint outside
    const unsigned bit = code[e] & (~code[e] + 1);                  // its lowest outcode bit
    p[e] = border_crossing(a, b, bit, window);
    code[e] = clip_outcode(p[e], window);
  }
  return std::nullopt;
}

}  // namespace sightline::raster
