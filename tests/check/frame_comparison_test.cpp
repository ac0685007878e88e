#include "check/frame_comparison.hpp"

#include <gtest/gtest.h>

#include "raster/render_zbuffer.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::check {
namespace {

using sightline::testing::append_mesh;

Camera forward_camera(int w, int h) {
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.fov_y_deg = 60;
  c.width = w;
  c.height = h;
  c.near = 0.5;
  c.far = 50;
  return c;
}

// Two quads at different depths: the near one covers the middle of the far one.
Scene two_quads() {
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {{-5, -5, -6}, {5, -5, -6}, {5, 5, -6}, {-5, 5, -6}}, {{0, 1, 2}, {0, 2, 3}}, "far");
  append_mesh(scene, {{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}}, {{0, 1, 2}, {0, 2, 3}}, "near");
  return scene;
}

TEST(FrameComparison, IdenticalFramesAgreeEverywhere) {
  const Scene scene = two_quads();
  const Camera camera = forward_camera(64, 48);
  const Frame f = raster::render_zbuffer_reference(scene, camera, {});
  const FrameComparison c = compare_frames(scene, camera, f, f, 8, scene.bounds.center());
  EXPECT_EQ(c.stats.agree, f.pixel_count());
  EXPECT_EQ(c.stats.all().total(), 0u);
  EXPECT_EQ(c.stats.depth_rel_max, 0.0);
}

TEST(FrameComparison, OnePlantedWrongIdIsExactlyOneErrorAtThatPixel) {
  const Scene scene = two_quads();
  const Camera camera = forward_camera(64, 48);
  const Frame reference = raster::render_zbuffer_reference(scene, camera, {});
  Frame method = reference;
  const std::size_t planted = method.index(32, 24);  // the middle of the near quad, far from its edges
  ASSERT_GE(method.id[planted], 2u);
  method.id[planted] = 0;  // claim the far quad is visible there
  const FrameComparison c = compare_frames(scene, camera, method, reference, 8, scene.bounds.center());
  EXPECT_EQ(c.stats.all().error, 1u);
  EXPECT_EQ(c.stats.all().edge + c.stats.all().depth_tie, 0u);
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_EQ(c.errors[0].x, 32);
  EXPECT_EQ(c.errors[0].y, 24);
  EXPECT_EQ(c.errors[0].method_id, 0u);
  EXPECT_EQ(c.classes[planted], PixelClass::Error);
}

TEST(FrameComparison, APlantedMissIsAHitMissError) {
  const Scene scene = two_quads();
  const Camera camera = forward_camera(64, 48);
  const Frame reference = raster::render_zbuffer_reference(scene, camera, {});
  Frame method = reference;
  method.id[method.index(5, 5)] = kNoHit;
  const FrameComparison c = compare_frames(scene, camera, method, reference, 8, scene.bounds.center());
  EXPECT_EQ(c.stats.hit_miss.error, 1u);
  EXPECT_EQ(c.stats.id_mismatch.total(), 0u);
}

TEST(FrameComparison, SwappingIdsAcrossASharedEdgeIsAnEdgeNotAnError) {
  // Pixels whose centres lie on the quad's diagonal may go to either triangle.
  Scene scene;
  scene.source = "test";
  // The diagonal from (-1,-1) to (1,1) at depth 2 with a 90 degree square view passes through
  // pixel centres of a square image.
  append_mesh(scene, {{-2, -2, -2}, {2, -2, -2}, {2, 2, -2}, {-2, 2, -2}}, {{0, 1, 2}, {0, 2, 3}});
  Camera camera = forward_camera(64, 64);
  camera.fov_y_deg = 90;
  const Frame reference = raster::render_zbuffer_reference(scene, camera, {});
  Frame method = reference;
  const std::size_t on_diagonal = method.index(40, 23);  // centre (40.5, 23.5): on x + y = 64
  method.id[on_diagonal] = 1 - method.id[on_diagonal];
  const FrameComparison c = compare_frames(scene, camera, method, reference, 8, scene.bounds.center());
  EXPECT_EQ(c.stats.all().edge, 1u);
  EXPECT_EQ(c.stats.all().error, 0u);
}

TEST(FrameComparison, DuplicateCoplanarTrianglesAreDepthTies) {
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {{-2, -2, -3}, {2, -2, -3}, {0, 2, -3}}, {{0, 1, 2}}, "a");
  append_mesh(scene, {{-2, -2, -3}, {2, -2, -3}, {0, 2, -3}}, {{0, 1, 2}}, "b");
  const Camera camera = forward_camera(48, 48);
  const Frame reference = raster::render_zbuffer_reference(scene, camera, {});
  Frame method = reference;
  const std::size_t inside = method.index(24, 24);
  ASSERT_EQ(method.id[inside], 0u);
  method.id[inside] = 1;
  const FrameComparison c = compare_frames(scene, camera, method, reference, 8, scene.bounds.center());
  EXPECT_EQ(c.stats.all().depth_tie, 1u);
  EXPECT_EQ(c.stats.all().error, 0u);
}

TEST(FrameComparison, ZBufferAgreesWithTheRayCasterOnRandomScenes) {
  const int cases = 12 * sightline::testing::test_scale();
  for (int seed = 1; seed <= cases; ++seed) {
    const Scene scene = sightline::testing::random_soup(static_cast<unsigned>(seed), 300);
    const Camera camera = sightline::testing::random_camera(static_cast<unsigned>(seed), 160, 120);
    const raycast::RayCaster caster(scene);
    const Frame reference = caster.render(camera);
    for (int bits : {4, 8, 16}) {
      raster::ZBufferOptions options;
      options.subpixel_bits = bits;
      const Frame method = raster::render_zbuffer_reference(scene, camera, options);
      const FrameComparison c = compare_frames(scene, camera, method, reference, bits, caster.local_origin());
      EXPECT_EQ(c.stats.all().error, 0u) << "seed " << seed << " bits " << bits
                                         << (c.errors.empty() ? "" : ": " + c.errors[0].reason);
      EXPECT_LT(c.stats.depth_rel_max, 1e-6) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace sightline::check
