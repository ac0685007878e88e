#include "raster/clip_homogeneous.hpp"

#include "core/clip_half_space.hpp"

namespace sightline::raster {

double plane_distance(const ClipPoint& p, std::uint32_t bit, const ClipVolume& volume) {
  switch (bit) {
    case kClipNear: return (volume.orthographic ? p.depth : p.w) - volume.near;
    case kClipFar: return volume.far - (volume.orthographic ? p.depth : p.w);
    case kClipLeft: return volume.guard_x * p.w + p.x;
    case kClipRight: return volume.guard_x * p.w - p.x;
    case kClipBottom: return volume.guard_y * p.w + p.y;
    default: return volume.guard_y * p.w - p.y;  // kClipTop
  }
}

std::uint32_t outcode(const ClipPoint& p, const ClipVolume& volume) {
  std::uint32_t code = 0;
  for (std::uint32_t bit = kClipNear; bit <= kClipTop; bit <<= 1)
    if (plane_distance(p, bit, volume) < 0.0) code |= bit;
  return code;
}

std::size_t clip_triangle(const std::array<ClipPoint, 3>& tri, std::uint32_t planes, const ClipVolume& volume,
                          ClippedPolygon& out) {
  // Ping-pong between two buffers, one plane at a time, near first (it removes w <= 0).
  ClippedPolygon scratch;
  ClipPoint* src = scratch.data();
  ClipPoint* dst = out.data();
  src[0] = tri[0];
  src[1] = tri[1];
  src[2] = tri[2];
  std::size_t count = 3;
  const auto lerp = [](const ClipPoint& a, const ClipPoint& b, double t) {
    return ClipPoint{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.w + t * (b.w - a.w), a.depth + t * (b.depth - a.depth)};
  };
  for (std::uint32_t bit = kClipNear; bit <= kClipTop; bit <<= 1) {
    if (!(planes & bit)) continue;
    count = clip_to_half_space(src, count, dst, [&](const ClipPoint& p) { return plane_distance(p, bit, volume); },
                               lerp);
    std::swap(src, dst);
    if (count < 3) return 0;
  }
  if (src != out.data())
    for (std::size_t i = 0; i < count; ++i) out[i] = src[i];
  return count;
}

}  // namespace sightline::raster
