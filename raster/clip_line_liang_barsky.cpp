// Liang-Barsky line clipping: the segment a + t (b - a), t in [0, 1], against the four borders as
// inequalities p t <= q; entering borders (p < 0) raise t0, leaving ones (p > 0) lower t1, and the
// segment is rejected as soon as t0 > t1.
#include <cmath>

#include "raster/clip_line.hpp"

namespace sightline::raster {

std::optional<ClippedSegment> clip_line_liang_barsky(const glm::dvec2& a, const glm::dvec2& b,
                                                     const ClipRect& window) {
  if (!(window.xmin <= window.xmax && window.ymin <= window.ymax)) return std::nullopt;
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return std::nullopt;
  const glm::dvec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - window.xmin, window.xmax - a.x, a.y - window.ymin, window.ymax - a.y};
  double t0 = 0.0, t1 = 1.0;
  int enter = -1, leave = -1;  // the border that set t0 / t1, to place that end on it exactly
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return std::nullopt;  // parallel to this border and outside it
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      if (t > t1) return std::nullopt;
      if (t > t0) {
        t0 = t;
        enter = i;
      }
    } else {
      if (t < t0) return std::nullopt;
      if (t < t1) {
        t1 = t;
        leave = i;
      }
    }
  }
  // The ends: on the border that set them, a + (q d) / p with the border coordinate exact.
  const auto end_on = [&](int border, const glm::dvec2& endpoint) {
    if (border < 0) return endpoint;
    const double border_value[4] = {window.xmin, window.xmax, window.ymin, window.ymax};
    const double v = border_value[border];
    if (border < 2) return glm::dvec2{v, a.y + ((v - a.x) * d.y) / d.x};
    return glm::dvec2{a.x + ((v - a.y) * d.x) / d.y, v};
  };
  return ClippedSegment{end_on(enter, a), end_on(leave, b)};
}

}  // namespace sightline::raster
