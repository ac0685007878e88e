// The z-buffer with orthographic cameras against independent answers: a brute-force double
// oracle along each pixel's parallel ray, the ray caster, and a scene whose frame is known.
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <sightline/error.hpp>
#include "core/view_transform.hpp"
#include "raster/render_zbuffer.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/support/brute_force_ray.hpp"
#include "tests/support/calibrated_camera.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raster {
namespace {

using sightline::testing::append_mesh;

TEST(ZBufferOrthographic, EveryPixelTheOracleIsSureOfHasItsTriangleAndDepth) {
  // 16 sub-pixel bits: vertex snapping moves edges by under 1e-5 pixel, within the oracle's margin
  // for every triangle wider than a hundredth of a pixel.
  ZBufferOptions options;
  options.subpixel_bits = 16;
  options.cull = CullMode::Off;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Scene scene = sightline::testing::random_soup(seed, 300);
    const Camera camera = sightline::testing::orthographic_variant(sightline::testing::random_camera(seed, 96, 72));
    const ViewTransform view = make_view_transform(camera);
    const Frame frame = render_zbuffer(scene, camera, options);
    const Frame cast = raycast::RayCaster(scene).render(camera);
    int compared = 0, hits = 0;
    for (int y = 0; y < camera.height; ++y)
      for (int x = 0; x < camera.width; ++x) {
        const sightline::testing::BruteHit want = sightline::testing::brute_force_hit(
            scene, view.pixel_ray_origin(x, y), view.forward, camera.near, camera.far, 1e-3, 1e-4);
        if (want.unsure) continue;
        ++compared;
        const std::size_t i = frame.index(x, y);
        const std::string where = fmt::format("seed {} pixel {}, {}", seed, x, y);
        ASSERT_EQ(frame.id[i], want.id) << where;
        ASSERT_EQ(cast.id[i], want.id) << where;
        if (want.id == kNoHit) {
          EXPECT_EQ(frame.depth[i], kNoDepth) << where;
          continue;
        }
        ++hits;
        // The stored value has float32's 2^-23 of the clip range; the readout adds two roundings.
        EXPECT_NEAR(frame.depth[i], want.t, 4e-7 * (camera.far - camera.near) + 2e-7 * want.t) << where;
      }
    EXPECT_GT(compared, camera.width * camera.height / 2) << seed;
    EXPECT_GT(hits, 300) << seed;
  }
}

TEST(ZBufferOrthographic, AFrontoParallelQuadKeepsItsSizeAtEveryDepth) {
  // Two 2 x 2 quads at depths 3 and 9, side by side: with pixels of 0.1 each covers exactly
  // 20 x 20 pixels at its own depth (perspective would shrink the far one).
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {{-3, -1, -3}, {-1, -1, -3}, {-1, 1, -3}, {-3, 1, -3}}, {{0, 1, 2}, {0, 2, 3}}, "near quad");
  append_mesh(scene, {{1, -1, -9}, {3, -1, -9}, {3, 1, -9}, {1, 1, -9}}, {{0, 1, 2}, {0, 2, 3}}, "far quad");
  const Camera camera = orthographic_camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0.1, 80, 30, 0.5, 20.0);
  for (const RasterPath path : {RasterPath::Reference, RasterPath::Fast}) {
    ZBufferOptions options;
    options.path = path;
    const Frame frame = render_zbuffer(scene, camera, options);
    int near_pixels = 0, far_pixels = 0;
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 80; ++x) {
        const std::size_t i = frame.index(x, y);
        const bool rows = y >= 5 && y < 25;
        const bool near_quad = rows && x >= 10 && x < 30, far_quad = rows && x >= 50 && x < 70;
        ASSERT_EQ(frame.id[i] != kNoHit, near_quad || far_quad) << x << ", " << y;
        if (near_quad) {
          ++near_pixels;
          EXPECT_NEAR(frame.depth[i], 3.0f, 1e-5f);
          EXPECT_LT(frame.id[i], 2u);
        }
        if (far_quad) {
          ++far_pixels;
          EXPECT_NEAR(frame.depth[i], 9.0f, 1e-5f);
          EXPECT_GE(frame.id[i], 2u);
        }
      }
    EXPECT_EQ(near_pixels, 400);
    EXPECT_EQ(far_pixels, 400);
  }
}

TEST(ZBufferOrthographic, BackFacesAreThoseTurnedFromTheViewDirection) {
  // A closed octahedron seen along -Z from far off to one side of its axis: under perspective from
  // a nearby eye the set of faces turned towards the eye differs; orthographic culling keeps the
  // four faces with dot(normal, +Z) > 0 and the frame equals the one without culling.
  Scene scene;
  scene.source = "test";
  const std::vector<glm::dvec3> v{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  append_mesh(scene, v, {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}, "octahedron");
  ASSERT_TRUE(scene.meshes[0].report.closed);
  const Camera camera = orthographic_camera({0.2, 0.1, 5}, {0.2, 0.1, 0}, {0, 1, 0}, 0.05, 64, 64, 0.5, 10.0);
  ZBufferOptions culled, all;
  culled.cull = CullMode::On;
  all.cull = CullMode::Off;
  ZBufferStats stats;
  const Frame with = render_zbuffer(scene, camera, culled, &stats);
  const Frame without = render_zbuffer(scene, camera, all);
  EXPECT_EQ(stats.primitives.culled_backface, 4u);
  EXPECT_EQ(with.id, without.id);
  for (const std::uint32_t id : with.id) EXPECT_TRUE(id == kNoHit || id < 4u) << id;
}

TEST(ZBufferOrthographic, DepthFormatExperimentsAreRefused) {
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}}, {{0, 1, 2}}, "triangle");
  ZBufferOptions options;
  options.depth_format = DepthFormat::Fixed24;
  EXPECT_THROW(render_zbuffer(scene, orthographic_camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0.1, 8, 8, 0.5, 9.0), options), Error);
}

}  // namespace
}  // namespace sightline::raster
