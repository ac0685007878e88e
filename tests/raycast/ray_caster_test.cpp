#include "raycast/ray_caster.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <sightline/error.hpp>
#include "core/view_transform.hpp"
#include "raster/render_zbuffer.hpp"
#include "tests/support/brute_force_ray.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raycast {
namespace {

using sightline::testing::append_mesh;

// A closed octahedron of radius r around c (8 triangles, outward).
void append_octahedron(Scene& scene, glm::dvec3 c, double r) {
  const std::vector<glm::dvec3> v{c + glm::dvec3(r, 0, 0), c + glm::dvec3(-r, 0, 0), c + glm::dvec3(0, r, 0),
                                  c + glm::dvec3(0, -r, 0), c + glm::dvec3(0, 0, r), c + glm::dvec3(0, 0, -r)};
  append_mesh(scene, v, {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}},
              "octahedron");
}

TEST(RayCaster, RaysThroughVerticesAndSharedEdgesOfAClosedMeshNeverMiss) {
  Scene scene;
  scene.source = "test";
  append_octahedron(scene, {0.1, -0.2, 0.3}, 1.0);
  ASSERT_TRUE(scene.meshes[0].report.closed);
  const RayCaster caster(scene);
  int rays = 0, entering = 0;
  for (const glm::dvec3& eye : {glm::dvec3(3, 2.5, 4), glm::dvec3(-5, 1, 0.5), glm::dvec3(0.2, -4, -3)}) {
    std::vector<glm::dvec3> targets(scene.vertices.begin(), scene.vertices.end());
    for (const Triangle& t : scene.triangles)
      for (int e = 0; e < 3; ++e) {
        const glm::dvec3 a = scene.vertices[t[e]], b = scene.vertices[t[(e + 1) % 3]];
        for (double s : {0.5, 0.25, 1.0 / 3.0}) targets.push_back(a + s * (b - a));
      }
    for (const glm::dvec3& target : targets) {
      const glm::dvec3 d = target - eye;
      const auto hit = caster.intersect(eye, d, 0.0, 10.0);
      // A ray that enters the solid at the vertex or edge must hit; rays that only graze the
      // silhouette are allowed to miss. Entering: just past the target the ray is inside, which
      // for an octahedron means |p - centre|_1 < r.
      const glm::dvec3 beyond = target + 1e-6 * glm::normalize(d) - glm::dvec3(0.1, -0.2, 0.3);
      const bool enters = std::abs(beyond.x) + std::abs(beyond.y) + std::abs(beyond.z) < 1.0 - 1e-9;
      ++rays;
      if (enters) {
        ++entering;
        ASSERT_TRUE(hit.has_value()) << "ray to (" << target.x << ", " << target.y << ", " << target.z << ")";
        EXPECT_NEAR(hit->t, 1.0, 1e-5);
      }
    }
  }
  EXPECT_GT(rays, 100);
  EXPECT_GT(entering, 40);
}

TEST(RayCaster, DepthAndIdMatchTheZBufferOnAFrontoParallelQuad) {
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {{-10, -10, -4}, {10, -10, -4}, {10, 10, -4}, {-10, 10, -4}}, {{0, 1, 2}, {0, 2, 3}});
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.fov_y_deg = 90;
  c.width = 64;
  c.height = 48;
  c.near = 0.5;
  c.far = 100;
  const Frame f = render_raycast(scene, c);
  for (std::size_t i = 0; i < f.pixel_count(); ++i) {
    ASSERT_NE(f.id[i], kNoHit);
    EXPECT_NEAR(f.depth[i], 4.0f, 4.0f * 1e-6f);
  }
}

TEST(RayCaster, OrthographicRaysAreParallelAndStartOnTheEyePlane) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Scene scene = testing::random_soup(seed, 300);
    const RayCaster caster(scene);
    const Camera perspective = testing::random_camera(seed, 64, 48);
    // Far enough back that the soup is in front; each pixel 3/64 wide: the image spans the box.
    const glm::dvec3 forward = glm::normalize(perspective.target - perspective.eye);
    const Camera camera = orthographic_camera(perspective.target - 4.0 * forward, perspective.target, perspective.up,
                                              3.0 / 64.0, 64, 48, 1.0, 7.0);
    const Frame frame = caster.render(camera);
    const ViewTransform view = make_view_transform(camera);
    int compared = 0, hits = 0;
    for (int y = 0; y < camera.height; ++y)
      for (int x = 0; x < camera.width; ++x) {
        const testing::BruteHit want = testing::brute_force_hit(scene, view.pixel_ray_origin(x, y), view.forward, camera.near, camera.far);
        if (want.unsure) continue;
        ++compared;
        const std::size_t i = frame.index(x, y);
        ASSERT_EQ(frame.id[i], want.id) << "seed " << seed << " pixel " << x << ", " << y;
        if (want.id == kNoHit) continue;
        ++hits;
        EXPECT_NEAR(frame.depth[i], want.t, 1e-5 * want.t) << "seed " << seed << " pixel " << x << ", " << y;
      }
    EXPECT_GT(compared, 64 * 48 / 2) << seed;
    EXPECT_GT(hits, 200) << seed;
  }
}

TEST(RayCaster, AnOrthographicViewOfAFrontoParallelQuadHasOneDepthAndExactExtent) {
  // A quad 2 x 2 units at depth 3 seen with pixels of 0.1: exactly the 20 x 20 pixels around the
  // image centre, every one at depth 3 (perspective would shrink it with distance).
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}}, {{0, 1, 2}, {0, 2, 3}}, "quad");
  const Camera camera = orthographic_camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0.1, 40, 30, 0.5, 10.0);
  const Frame frame = RayCaster(scene).render(camera);
  int covered = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const std::size_t i = frame.index(x, y);
      const bool inside = x >= 10 && x < 30 && y >= 5 && y < 25;
      ASSERT_EQ(frame.id[i] != kNoHit, inside) << x << ", " << y;
      if (inside) {
        ++covered;
        EXPECT_FLOAT_EQ(frame.depth[i], 3.0f);
      }
    }
  EXPECT_EQ(covered, 400);
}

TEST(RayCaster, PacketSizesAndThreadCountsGiveIdenticalFrames) {
  const Scene scene = sightline::testing::random_soup(3, 400);
  const Camera camera = sightline::testing::random_camera(3, 101, 67);  // odd sizes: partial tiles
  RayCastOptions options;
  std::optional<Frame> first;
  for (int packet : {16, 8, 4, 1})
    for (int threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      options.packet_size = packet;
      const Frame f = render_raycast(scene, camera, options);
      if (!first) {
        first = f;
        EXPECT_GT(covered_pixels(f), 100u);
        continue;
      }
      EXPECT_EQ(f.id, first->id) << "packet " << packet << " threads " << threads;
      EXPECT_EQ(f.depth, first->depth) << "packet " << packet << " threads " << threads;
    }
}

TEST(RayCaster, RejectsAnUnsupportedPacketSize) {
  const Scene scene = sightline::testing::random_soup(1, 10);
  RayCastOptions options;
  options.packet_size = 3;
  EXPECT_THROW(RayCaster(scene, options), Error);
}

TEST(RayCaster, LocalOriginKeepsPrecisionFarFromTheWorldOrigin) {
  // The same quad at the origin and translated by 1e6: depths agree to float precision.
  for (double offset : {0.0, 1e6}) {
    Scene scene;
    scene.source = "test";
    const glm::dvec3 o{offset, offset, offset};
    append_mesh(scene, {o + glm::dvec3(-1, -1, -4), o + glm::dvec3(1, -1, -4), o + glm::dvec3(1, 1, -4), o + glm::dvec3(-1, 1, -4)},
                {{0, 1, 2}, {0, 2, 3}});
    Camera c;
    c.eye = o;
    c.target = o + glm::dvec3(0, 0, -1);
    c.fov_y_deg = 60;
    c.width = 32;
    c.height = 32;
    c.near = 0.5;
    c.far = 100;
    const Frame f = render_raycast(scene, c);
    const std::size_t centre = f.index(16, 16);
    ASSERT_NE(f.id[centre], kNoHit) << offset;
    EXPECT_NEAR(f.depth[centre], 4.0f, 4e-5f) << offset;
  }
}

}  // namespace
}  // namespace sightline::raycast
