// Clipping triangles in homogeneous clip space against the near/far planes and the x/y guard band.
//
// Planes are tested on w (= linear view depth) directly: near w >= near, far w <= far, and the
// guard band |x| <= guard_x * w, |y| <= guard_y * w. An orthographic view (w = 1) tests near and
// far on the clip point's depth instead. The guard band is as large as the fixed-point
// format allows (raster/fixed_point.hpp), so only triangles reaching far beyond the screen, or
// crossing the near/far planes, are clipped at all; triangles wholly inside skip clipping and
// triangles wholly outside one plane are rejected by their outcodes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/view_transform.hpp"

namespace sightline::raster {

enum ClipPlaneBit : std::uint32_t {
  kClipNear = 1u << 0,
  kClipFar = 1u << 1,
  kClipLeft = 1u << 2,
  kClipRight = 1u << 3,
  kClipBottom = 1u << 4,
  kClipTop = 1u << 5,
};

struct ClipVolume {
  double near = 0.01, far = 100.0;
  double guard_x = 1.0, guard_y = 1.0;  // in NDC units (the screen spans [-1, 1])
  bool orthographic = false;            // near and far bound ClipPoint::depth (w is 1), not w
};

// Signed distance of p to plane `bit` (>= 0 inside), the one definition used by outcodes and clipping.
double plane_distance(const ClipPoint& p, std::uint32_t bit, const ClipVolume& volume);

// Bit set of the planes p is outside of.
std::uint32_t outcode(const ClipPoint& p, const ClipVolume& volume);

// Room for a triangle clipped by all six planes (each plane adds at most one vertex).
inline constexpr std::size_t kMaxClippedVertices = 3 + 6;
using ClippedPolygon = std::array<ClipPoint, kMaxClippedVertices>;

// Clips triangle tri against the planes in `planes` (usually the OR of its vertex outcodes) in a
// fixed plane order. Writes the convex polygon to out and returns its vertex count (0: nothing
// left). The caller fans it as (out[0], out[k], out[k + 1]).
std::size_t clip_triangle(const std::array<ClipPoint, 3>& tri, std::uint32_t planes, const ClipVolume& volume,
                          ClippedPolygon& out);

}  // namespace sightline::raster
