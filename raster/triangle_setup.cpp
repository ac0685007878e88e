#include "raster/triangle_setup.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sightline::raster {
namespace {

// fixed * 2^-S, exactly (a power of two scales without rounding): ldexp's value without its call.
double to_pixels(std::int64_t fixed, int subpixel_bits) {
  return static_cast<double>(fixed) * (1.0 / static_cast<double>(std::int64_t{1} << subpixel_bits));
}

// Smallest pixel index whose sample coordinate is >= fixed (axis of `size` pixels).
int first_pixel_at_or_after(std::int64_t fixed, int size, int subpixel_bits) {
  // Sample of pixel i is (i + 0.5 - size / 2) * 2^S; all terms are exact dyadic doubles.
  const double i = std::ceil(to_pixels(fixed, subpixel_bits) + 0.5 * size - 0.5);
  return static_cast<int>(std::clamp(i, -1.0, static_cast<double>(size)));
}

// Largest pixel index whose sample coordinate is <= fixed.
int last_pixel_at_or_before(std::int64_t fixed, int size, int subpixel_bits) {
  const double i = std::floor(to_pixels(fixed, subpixel_bits) + 0.5 * size - 0.5);
  return static_cast<int>(std::clamp(i, -1.0, static_cast<double>(size)));
}

// 1/w of the unsnapped triangle's screen-space plane at each snapped vertex. `snapped` and
// `inv_w` are in the (possibly mirrored) setup order; `clip` is in the caller's order.
std::array<double, 3> exact_plane_inv_w(const std::array<ClipPoint, 3>& clip, const ScreenMapping& mapping,
                                        const std::array<FixedPoint, 3>& snapped, const std::array<double, 3>& inv_w,
                                        bool mirrored) {
  std::array<std::array<double, 2>, 3> u;  // unsnapped positions in fixed units, setup order
  for (int i = 0; i < 3; ++i) {
    const ClipPoint& p = clip[mirrored && i > 0 ? 3 - i : i];
    u[i] = {(p.x / p.w) * mapping.fixed_per_ndc_x, -(p.y / p.w) * mapping.fixed_per_ndc_y};
  }
  const auto cross = [](const std::array<double, 2>& a, const std::array<double, 2>& b, double px, double py) {
    return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
  };
  const double area = cross(u[0], u[1], u[2][0], u[2][1]);
  if (!(std::abs(area) > 0.0)) return inv_w;  // degenerate before snapping: keep the vertex values
  std::array<double, 3> result{};
  for (int j = 0; j < 3; ++j) {
    const double px = static_cast<double>(snapped[j].x), py = static_cast<double>(snapped[j].y);
    // Barycentrics of the snapped vertex in the unsnapped triangle (close to a unit vector).
    const double l0 = cross(u[1], u[2], px, py) / area, l1 = cross(u[2], u[0], px, py) / area;
    const double l2 = 1.0 - l0 - l1;
    // Positive weights keep the per-sample sum free of cancellation; a vertex can only go
    // non-positive through absurd extrapolation, where its own 1/w is the better value.
    const double value = l0 * inv_w[0] + l1 * inv_w[1] + l2 * inv_w[2];
    result[j] = value > 0.0 ? value : inv_w[j];
  }
  return result;
}

}  // namespace

bool setup_triangle(const std::array<ClipPoint, 3>& clip, const ScreenMapping& mapping, TriangleSetup& out) {
  // Snap.
  std::array<FixedPoint, 3> v{snap_to_fixed(clip[0], mapping), snap_to_fixed(clip[1], mapping),
                              snap_to_fixed(clip[2], mapping)};
  std::array<double, 3> inv_w{stored_depth(clip[0], mapping), stored_depth(clip[1], mapping), stored_depth(clip[2], mapping)};
  std::int64_t area2 = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
  if (area2 == 0) return false;
  out.mirrored = area2 < 0;
  if (out.mirrored) {
    std::swap(v[1], v[2]);
    std::swap(inv_w[1], inv_w[2]);
    area2 = -area2;
  }

  // Pixel bounds of the samples the triangle can cover.
  const std::int64_t min_fx = std::min({v[0].x, v[1].x, v[2].x}), max_fx = std::max({v[0].x, v[1].x, v[2].x});
  const std::int64_t min_fy = std::min({v[0].y, v[1].y, v[2].y}), max_fy = std::max({v[0].y, v[1].y, v[2].y});
  const int s = mapping.subpixel_bits;
  out.min_x = std::max(first_pixel_at_or_after(min_fx, mapping.width, s), 0);
  out.max_x = std::min(last_pixel_at_or_before(max_fx, mapping.width, s), mapping.width - 1);
  out.min_y = std::max(first_pixel_at_or_after(min_fy, mapping.height, s), 0);
  out.max_y = std::min(last_pixel_at_or_before(max_fy, mapping.height, s), mapping.height - 1);
  if (!mapping.samples_anywhere && (out.min_x > out.max_x || out.min_y > out.max_y)) return false;

  // Edge functions and the top-left rule.
  for (int i = 0; i < 3; ++i) {
    const FixedPoint& from = v[(i + 1) % 3];
    const FixedPoint& to = v[(i + 2) % 3];
    const std::int64_t dx = to.x - from.x, dy = to.y - from.y;
    out.a[i] = -dy;
    out.b[i] = dx;
    out.c[i] = dy * from.x - dx * from.y;
    const bool top = dy == 0 && dx > 0;  // horizontal, interior below (y down)
    const bool left = dy < 0;            // going up: the interior is to its right
    out.bias[i] = (top || left) ? 0 : 1;
  }

  // Depth weights. Snapping decides coverage only: each snapped vertex gets the 1/w of the exact
  // (unsnapped) plane at its snapped position, so the interpolated depth is the true depth at the
  // sample, not that of a plane tilted by snapping. Any affine function is a combination of the
  // three edge functions, so the per-sample expression stays the same.
  const std::array<double, 3> plane_inv_w = exact_plane_inv_w(clip, mapping, v, inv_w, out.mirrored);
  const double area = static_cast<double>(area2);
  for (int i = 0; i < 3; ++i) out.depth_weight[i] = static_cast<float>(plane_inv_w[i] / area);
  out.vertex = v;
  out.area2 = area2;
  out.inv_w = inv_w;
  out.plane_inv_w = plane_inv_w;
  return true;
}

}  // namespace sightline::raster
