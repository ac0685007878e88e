#include "bsp/screen_fragments_p.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bsp/traversal.hpp"
#include "core/clip_half_space.hpp"
#include "core/pixel_filter.hpp"
#include "core/shading.hpp"
#include "core/view_transform.hpp"

namespace sightline::bsp {
namespace {

constexpr double kUlp = std::numeric_limits<double>::epsilon() / 2;
constexpr double kPi = 3.14159265358979323846;

// Clips fragment corners (clip space) to near <= depth <= far (w for a pinhole, which equals its
// depth) and projects them to pixel coordinates; the clipped corners are left in a[0, n).
std::size_t clip_and_project(std::vector<ClipPoint>& a, std::vector<ClipPoint>& b,
                             const ViewTransform& view, std::vector<glm::dvec2>& out) {
  const auto lerp = [](const ClipPoint& u, const ClipPoint& v, double t) {
    return ClipPoint{u.x + t * (v.x - u.x), u.y + t * (v.y - u.y), u.w + t * (v.w - u.w), u.depth + t * (v.depth - u.depth)};
  };
  b.resize(a.size() + 1);
  std::size_t n = clip_to_half_space(a.data(), a.size(), b.data(), [&](const ClipPoint& p) { return p.depth - view.near; }, lerp);
  a.resize(n + 1);
  n = clip_to_half_space(b.data(), n, a.data(), [&](const ClipPoint& p) { return view.far - p.depth; }, lerp);
  out.clear();
  for (std::size_t i = 0; i < n; ++i)  // the z-buffer's mapping: pixel centres at i + 0.5
    out.push_back({(a[i].x / a[i].w + 1.0) * 0.5 * view.width, (1.0 - a[i].y / a[i].w) * 0.5 * view.height});
  return n;
}

// The bound on how far the projected polygon's edges lie from the exact fragment's (pixels):
// corners within `radius` (max norm, world; the corner rounding and the subtraction of the eye) move by at most sqrt(3) radius, which the
// projection's derivative, (clip axis - ndc forward) / w per NDC axis, scales at most by its
// largest value over the clipped corners (both factors are extreme at corners: ndc and 1 / w
// are affine on the screen polygon); plus 32 ulps of the largest coordinate for the double
// clipping, division and pixel-local translation (a first-order count, with margin).
// An orthographic projection's derivative is constant: scale / 2 pixels per NDC unit on each axis.
double edge_error(const ViewTransform& view, const ClipPoint* clipped, const glm::dvec2* screen, std::size_t n, double radius) {
  double ndc_x = 0.0, ndc_y = 0.0, inv_w = 0.0, largest = 0.0;
  if (view.orthographic) {
    for (std::size_t i = 0; i < n; ++i) largest = std::max({largest, std::abs(screen[i].x), std::abs(screen[i].y)});
    const double gain = 0.5 * (view.width * view.scale_x + view.height * view.scale_y);
    return std::sqrt(3.0) * radius * gain + 32.0 * kUlp * (largest + view.width + view.height);
  }
  for (std::size_t i = 0; i < n; ++i) {
    ndc_x = std::max(ndc_x, std::abs(clipped[i].x / clipped[i].w));
    ndc_y = std::max(ndc_y, std::abs(clipped[i].y / clipped[i].w));
    inv_w = std::max(inv_w, 1.0 / clipped[i].w);
    largest = std::max({largest, std::abs(screen[i].x), std::abs(screen[i].y)});
  }
  const double gain = 0.5 * view.width * (glm::length(view.clip_x_axis()) + ndc_x) +
                      0.5 * view.height * (glm::length(view.clip_y_axis()) + ndc_y);
  return std::sqrt(3.0) * radius * gain * inv_w + 32.0 * kUlp * (largest + view.width + view.height);
}

}  // namespace

ScreenFragments project_fragments(const Scene& scene, const Tree& tree, const Camera& camera, CullMode cull,
                                  ExactCoverageStats& s) {
  const ViewTransform view = make_view_transform(camera);
  const std::vector<raster::CulledFaces> culling = raster::decide_culling(scene, camera, cull);
  const ViewFrustum frustum = make_view_frustum(camera);
  ScreenFragments out;
  std::vector<ClipPoint> a, b;
  std::vector<glm::dvec2> screen;
  const double eye_extent = std::max({std::abs(camera.eye.x), std::abs(camera.eye.y), std::abs(camera.eye.z)});
  for (const std::uint32_t f : fragment_order(tree, view_point(camera), VisitOrder::FrontToBack, &frustum, s.traversal)) {
    if (f == kNone) continue;
    ++s.fragments;
    const Fragment& fragment = tree.fragments[f];
    const Triangle& tri = scene.triangles[fragment.triangle];
    const double facing = raster::facing(scene.vertices[tri[0]], scene.vertices[tri[1]], scene.vertices[tri[2]], view);
    if (raster::is_culled(culling[scene.triangle_mesh[fragment.triangle]], facing)) {
      ++s.fragments_culled;
      continue;
    }
    a.clear();
    double radius = 0.0, extent = eye_extent;
    for (std::uint32_t k = 0; k < fragment.corner_count; ++k) {
      const FragmentCorner& corner = tree.corners[fragment.first_corner + k];
      a.push_back(view.to_clip(corner.point));
      radius = std::max(radius, static_cast<double>(corner.radius));
      extent = std::max({extent, std::abs(corner.point.x), std::abs(corner.point.y), std::abs(corner.point.z)});
    }
    const std::size_t n = clip_and_project(a, b, view, screen);
    const double area = n >= 3 ? polygon_area(screen.data(), n) : 0.0;
    if (n < 3) {
      ++s.fragments_clipped;
      continue;
    }
    ScreenPolygon p;
    // The corner - eye subtraction rounds like one more ulp of the largest coordinate.
    p.edge_error_px = edge_error(view, a.data(), screen.data(), n, radius + 2.0 * kUlp * extent);
    if (area < 0.0) std::reverse(screen.begin(), screen.end());
    double lo_x = HUGE_VAL, hi_x = -HUGE_VAL, lo_y = HUGE_VAL, hi_y = -HUGE_VAL;
    for (const glm::dvec2& v : screen) {
      lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x), lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
    }
    // A convex polygon clipped to the image has no longer a perimeter than its clipped box.
    const double d = p.edge_error_px;
    p.image_perimeter_px = 2.0 * (std::max(0.0, std::min<double>(hi_x + d, view.width) - std::max(lo_x - d, 0.0)) +
                                  std::max(0.0, std::min<double>(hi_y + d, view.height) - std::max(lo_y - d, 0.0)));
    // A flat polygon or one just outside the image may still hide a true area up to d per unit of edge.
    const bool outside = hi_x <= 0.0 || hi_y <= 0.0 || lo_x >= view.width || lo_y >= view.height;
    if (!(std::abs(area) > 0.0) || outside) {
      if (!(std::abs(area) > 0.0)) ++s.fragments_clipped;
      out.unlisted_error_px2 += d * p.image_perimeter_px + kPi * d * d * static_cast<double>(n);
      continue;
    }
    const auto to_index = [](double v, int size) { return static_cast<int>(std::clamp(std::floor(v), 0.0, size - 1.0)); };
    p.x0 = to_index(lo_x, view.width), p.x1 = to_index(hi_x, view.width);
    p.y0 = to_index(lo_y, view.height), p.y1 = to_index(hi_y, view.height);
    p.first = static_cast<std::uint32_t>(out.points.size());
    p.count = static_cast<std::uint32_t>(screen.size());
    p.triangle = fragment.triangle;
    p.shade = glm::dvec3(shade_primitive(scene, fragment.triangle, camera.eye));
    out.points.insert(out.points.end(), screen.begin(), screen.end());
    out.polygons.push_back(p);
  }
  return out;
}

std::vector<std::vector<std::uint32_t>> band_polygon_lists(const ScreenFragments& fragments, int height) {
  const int band_count = (height + kBandRows - 1) / kBandRows;
  std::vector<std::vector<std::uint32_t>> lists(static_cast<std::size_t>(band_count));
  for (std::uint32_t p = 0; p < fragments.polygons.size(); ++p)
    for (int b = fragments.polygons[p].y0 / kBandRows; b <= fragments.polygons[p].y1 / kBandRows; ++b)
      lists[static_cast<std::size_t>(b)].push_back(p);
  return lists;
}

}  // namespace sightline::bsp
