#include "raster/wireframe.hpp"

#include <optional>
#include <vector>

#include "core/invariant.hpp"
#include "raster/clip_homogeneous.hpp"
#include "raster/clip_line.hpp"
#include "raster/line_midpoint.hpp"
#include "core/view_transform.hpp"

namespace sightline::raster {
namespace {

struct ClipSegment {
  ClipPoint a, b;
};

// The part of a -> b on the visible side of the near plane, interpolated from the inside end
// towards the outside one like the polygon clipper (core/clip_half_space.hpp).
std::optional<ClipSegment> clip_to_near(const ClipPoint& a, const ClipPoint& b, const ClipVolume& volume,
                                        WireframeStats& stats) {
  const double da = plane_distance(a, kClipNear, volume), db = plane_distance(b, kClipNear, volume);
  if (da >= 0.0 && db >= 0.0) return ClipSegment{a, b};
  if (da < 0.0 && db < 0.0) {
    ++stats.behind_near;
    return std::nullopt;
  }
  ++stats.near_clipped;
  const auto cut = [](const ClipPoint& in, const ClipPoint& out, double d_in, double d_out) {
    const double t = d_in / (d_in - d_out);
    return ClipPoint{in.x + t * (out.x - in.x), in.y + t * (out.y - in.y), in.w + t * (out.w - in.w),
                     in.depth + t * (out.depth - in.depth)};
  };
  if (da >= 0.0) return ClipSegment{a, cut(a, b, da, db)};
  return ClipSegment{cut(b, a, db, da), b};
}

// Pixel coordinates with pixel (x, y) at the point (x, y): its centre in screen space.
glm::dvec2 to_pixel_point(const ClipPoint& p, int width, int height) {
  return {(p.x / p.w + 1.0) * 0.5 * width - 0.5, (1.0 - p.y / p.w) * 0.5 * height - 0.5};
}

}  // namespace

WireframeStats draw_wireframe(const Scene& scene, const Camera& camera, Frame& frame, glm::vec3 color) {
  SL_CHECK(frame.width == camera.width && frame.height == camera.height);
  WireframeStats stats;
  // Which triangles won a pixel.
  std::vector<std::uint8_t> won(scene.triangles.size(), 0);
  for (const std::uint32_t id : frame.id)
    if (id != kNoHit) won.at(id) = 1;

  const ViewTransform view = make_view_transform(camera);
  ClipVolume volume;
  volume.near = view.near;
  volume.far = view.far;
  volume.orthographic = view.orthographic;
  const ClipRect viewport{0.0, 0.0, frame.width - 1.0, frame.height - 1.0};
  const auto row = static_cast<std::size_t>(frame.width);
  for (std::uint32_t id = 0; id < won.size(); ++id) {
    if (!won[id]) continue;
    ++stats.triangles;
    const Triangle& t = scene.triangles[id];
    const ClipPoint corner[3] = {view.to_clip(scene.vertices[t[0]]), view.to_clip(scene.vertices[t[1]]),
                                 view.to_clip(scene.vertices[t[2]])};
    for (int e = 0; e < 3; ++e) {
      ++stats.edges;
      const std::optional<ClipSegment> near_part = clip_to_near(corner[e], corner[(e + 1) % 3], volume, stats);
      if (!near_part) continue;
      // Cohen-Sutherland: nearly every edge is wholly on screen, its trivial accept is the cheapest
      // test there is (bench/clip2d_bench.cpp: half of Liang-Barsky's time on inside segments).
      const auto on_screen =
          clip_line_cohen_sutherland(to_pixel_point(near_part->a, frame.width, frame.height),
                                     to_pixel_point(near_part->b, frame.width, frame.height), viewport);
      if (!on_screen) {
        ++stats.off_screen;
        continue;
      }
      // Both ends are on the viewport after clipping, so every pixel of the line is too.
      const glm::ivec2 from = nearest_pixel(on_screen->from), to = nearest_pixel(on_screen->to);
      for_each_midpoint_line_pixel(from.x, from.y, to.x, to.y, [&](int x, int y) {
        ++stats.line_pixels;
        const std::size_t i = static_cast<std::size_t>(y) * row + static_cast<std::size_t>(x);
        if (frame.id[i] != id) return;  // another triangle is in front here: this part is hidden
        frame.color[i] = color;
        ++stats.pixels;
      });
    }
  }
  return stats;
}

}  // namespace sightline::raster
