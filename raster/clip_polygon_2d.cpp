#include "raster/clip_polygon_2d.hpp"

#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include "core/clip_half_space.hpp"

namespace sightline::raster {
namespace {

double cross(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

glm::dvec2 lerp_point(const glm::dvec2& a, const glm::dvec2& b, double t) { return a + t * (b - a); }

// Runs the shared core once per border, ping-ponging between two buffers, and drops repeated
// consecutive vertices at the end. `clip(src, n, dst, k)` clips against border k.
template <class ClipBorder>
std::vector<glm::dvec2> clip_borders(std::span<const glm::dvec2> polygon, std::size_t borders, ClipBorder&& clip) {
  std::vector<glm::dvec2> a(polygon.begin(), polygon.end()), b;
  for (std::size_t k = 0; k < borders && a.size() >= 3; ++k) {
    b.resize(2 * a.size());  // room for a crossing on every edge (the subject may be concave)
    b.resize(clip(a.data(), a.size(), b.data(), k));
    std::swap(a, b);
  }
  std::vector<glm::dvec2> out;
  for (const glm::dvec2& v : a)
    if (out.empty() || v != out.back()) out.push_back(v);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  if (out.size() < 3) out.clear();
  return out;
}

}  // namespace

double twice_signed_area(std::span<const glm::dvec2> polygon) {
  double sum = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) sum += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return sum;
}

std::vector<glm::dvec2> clip_polygon_to_rect(std::span<const glm::dvec2> polygon, const ClipRect& w) {
  if (!(w.xmin <= w.xmax && w.ymin <= w.ymax)) return {};
  return clip_borders(polygon, 4, [&](const glm::dvec2* in, std::size_t n, glm::dvec2* out, std::size_t k) {
    // Axis-aligned borders: distances are exact, and the crossing gets the border coordinate
    // exactly (interpolating it could land an ulp outside).
    const bool vertical = k < 2;
    const double border = k == 0 ? w.xmin : k == 1 ? w.xmax : k == 2 ? w.ymin : w.ymax;
    const double sign = (k == 0 || k == 2) ? 1.0 : -1.0;
    return clip_to_half_space(
        in, n, out, [&](const glm::dvec2& p) { return sign * ((vertical ? p.x : p.y) - border); },
        [&](const glm::dvec2& from, const glm::dvec2& to, double t) {
          glm::dvec2 v = lerp_point(from, to, t);
          (vertical ? v.x : v.y) = border;
          return v;
        });
  });
}

std::vector<glm::dvec2> clip_polygon_to_convex(std::span<const glm::dvec2> polygon,
                                               std::span<const glm::dvec2> window) {
  const std::size_t m = window.size();
  if (m < 3)
    throw Error(ErrorKind::InvalidArgument, "window", fmt::format("a convex window needs at least 3 vertices, got {}", m));
  const double area2 = twice_signed_area(window);
  if (!(std::abs(area2) > 0.0)) {
    // Zero area from points off one line: a polygon crossing itself, whose lobes cancel (a bowtie).
    for (std::size_t j = 2; j < m; ++j)
      if (cross(window[1] - window[0], window[j] - window[0]) != 0.0)
        throw Error(ErrorKind::InvalidArgument, "window", "the window is not convex (its edges cross, and its lobes' areas cancel)");
    throw Error(ErrorKind::InvalidArgument, "window", "the window has no area");
  }
  const double orientation = area2 > 0.0 ? 1.0 : -1.0;
  // Convex (and simple): every vertex is on the inner side of every edge (windows are small).
  // The relative slack accepts windows that are convex up to rounding, such as points on a circle.
  for (std::size_t i = 0; i < m; ++i) {
    const glm::dvec2 a = window[i], edge = window[(i + 1) % m] - a;
    for (std::size_t j = 0; j < m; ++j) {
      const glm::dvec2 to_vertex = window[j] - a;
      const double slack = 1e-12 * (std::abs(edge.x) + std::abs(edge.y)) * (std::abs(to_vertex.x) + std::abs(to_vertex.y));
      if (orientation * cross(edge, to_vertex) < -slack)
        throw Error(ErrorKind::InvalidArgument, "window",
                    fmt::format("the window is not convex (vertex {} is outside edge {})", j, i));
    }
  }
  return clip_borders(polygon, m, [&](const glm::dvec2* in, std::size_t n, glm::dvec2* out, std::size_t k) {
    // Inside border a -> b: the window's interior side, whatever its orientation.
    const glm::dvec2 a = window[k], edge = window[(k + 1) % m] - a;
    return clip_to_half_space(
        in, n, out, [&](const glm::dvec2& p) { return orientation * cross(edge, p - a); }, lerp_point);
  });
}

}  // namespace sightline::raster
