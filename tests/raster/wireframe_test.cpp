// The wireframe overlay: lines only on pixels their own triangle won, close to its projected edges,
// with edges cut by the near plane handled.
#include "raster/wireframe.hpp"

#include <cmath>
#include <gtest/gtest.h>

#include "raster/render_zbuffer.hpp"
#include "core/view_transform.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raster {
namespace {

Camera front_camera() {
  Camera camera;
  camera.eye = {0.0, 0.0, 3.0};
  camera.target = {0.0, 0.0, 0.0};
  camera.width = 96;
  camera.height = 64;
  camera.near = 0.1;
  camera.far = 10.0;
  return camera;
}

// Distance in pixels from pixel (x, y) to the projected edge a -> b (both in front of the eye).
double pixel_distance_to_edge(const ViewTransform& view, const glm::dvec3& a, const glm::dvec3& b, int x, int y) {
  const auto project = [&](const glm::dvec3& p) {
    const ClipPoint c = view.to_clip(p);
    return glm::dvec2{(c.x / c.w + 1.0) * 0.5 * view.width - 0.5, (1.0 - c.y / c.w) * 0.5 * view.height - 0.5};
  };
  const glm::dvec2 pa = project(a), pb = project(b), d = pb - pa;
  const double t = std::clamp(((x - pa.x) * d.x + (y - pa.y) * d.y) / (d.x * d.x + d.y * d.y), 0.0, 1.0);
  return std::hypot(x - pa.x - t * d.x, y - pa.y - t * d.y);
}

TEST(Wireframe, DrawsOnlyOnPixelsOfTheEdgesOwnTriangleNearItsEdges) {
  Scene scene;
  // A quad of two triangles, and a small triangle in front hiding part of it.
  sightline::testing::append_mesh(scene, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
  sightline::testing::append_mesh(scene, {{-0.2, -0.2, 1}, {0.6, -0.2, 1}, {0.2, 0.5, 1}}, {{0, 1, 2}});
  const Camera camera = front_camera();
  const Frame rendered = render_zbuffer_reference(scene, camera, {});
  Frame frame = rendered;
  const WireframeStats stats = draw_wireframe(scene, camera, frame, glm::vec3(1.0f, 0.0f, 1.0f));
  EXPECT_EQ(stats.triangles, 3u);
  EXPECT_EQ(stats.edges, 9u);
  EXPECT_GT(stats.pixels, 0u);
  EXPECT_LE(stats.pixels, stats.line_pixels);

  const ViewTransform view = make_view_transform(camera);
  std::uint64_t changed = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const std::size_t i = frame.index(x, y);
      if (frame.color[i] == rendered.color[i]) continue;
      ++changed;
      ASSERT_NE(frame.id[i], kNoHit);
      const Triangle& t = scene.triangles[frame.id[i]];
      double nearest = INFINITY;
      for (int e = 0; e < 3; ++e)
        nearest = std::min(nearest, pixel_distance_to_edge(view, scene.vertices[t[e]], scene.vertices[t[(e + 1) % 3]], x, y));
      EXPECT_LE(nearest, 1.0) << "pixel (" << x << ", " << y << ")";
    }
  EXPECT_GT(changed, 0u);
  EXPECT_LE(changed, stats.pixels);  // where two edges meet, a pixel is written twice
  // The quad's shared diagonal shows where it is not hidden: near the bottom-left corner.
  const ClipPoint corner = view.to_clip({-0.9, -0.9, 0});
  const int cx = static_cast<int>((corner.x / corner.w + 1) * 0.5 * camera.width);
  const int cy = static_cast<int>((1 - corner.y / corner.w) * 0.5 * camera.height);
  bool diagonal_seen = false;
  for (int d = -1; d <= 1; ++d) diagonal_seen |= frame.color[frame.index(cx + d, cy)] == glm::vec3(1.0f, 0.0f, 1.0f);
  EXPECT_TRUE(diagonal_seen);
}

TEST(Wireframe, HiddenTrianglesDrawNothing) {
  Scene scene;
  sightline::testing::append_mesh(scene, {{-0.3, -0.3, 0}, {0.3, -0.3, 0}, {0, 0.3, 0}}, {{0, 1, 2}});  // behind
  sightline::testing::append_mesh(scene, {{-2, -2, 1}, {2, -2, 1}, {2, 2, 1}, {-2, 2, 1}}, {{0, 1, 2}, {0, 2, 3}});
  const Camera camera = front_camera();
  Frame frame = render_zbuffer_reference(scene, camera, {});
  const WireframeStats stats = draw_wireframe(scene, camera, frame);
  EXPECT_EQ(stats.triangles, 2u);  // only the two in front won pixels
}

TEST(Wireframe, EdgesCrossingTheNearPlaneAreClippedInClipSpace) {
  // A ground plane running from behind the eye to far ahead.
  Scene scene;
  sightline::testing::append_mesh(scene, {{-5, -1, 10}, {5, -1, 10}, {5, -1, -20}, {-5, -1, -20}}, {{0, 1, 2}, {0, 2, 3}});
  Camera camera = front_camera();
  camera.eye = {0, 0, 0};
  camera.target = {0, -0.3, -1};
  Frame frame = render_zbuffer_reference(scene, camera, {});
  const Frame before = frame;
  const WireframeStats stats = draw_wireframe(scene, camera, frame);
  EXPECT_EQ(stats.triangles, 2u);
  EXPECT_GT(stats.near_clipped, 0u);
  EXPECT_GT(stats.pixels, 0u);
  // Deterministic.
  Frame again = before;
  draw_wireframe(scene, camera, again);
  EXPECT_EQ(again.color, frame.color);
}

}  // namespace
}  // namespace sightline::raster
