#include <cmath>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <random>

#include <sightline/error.hpp>
#include "raster/primitive_setup.hpp"
#include "raster/rasterize_triangle.hpp"
#include "raster/render_zbuffer.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raster {
namespace {

using sightline::testing::append_box;
using sightline::testing::append_mesh;

// Camera at the origin looking down -Z with a 90 degree field of view.
Camera forward_camera(int width = 64, int height = 64, double near = 0.5, double far = 100) {
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.up = {0, 1, 0};
  c.fov_y_deg = 90;
  c.width = width;
  c.height = height;
  c.near = near;
  c.far = far;
  return c;
}

Frame render(const Scene& scene, const Camera& camera, CullMode cull = CullMode::Off, ZBufferStats* stats = nullptr) {
  ZBufferOptions options;
  options.cull = cull;
  return render_zbuffer_reference(scene, camera, options, stats);
}

// A quad facing the camera at depth z spanning [x0, x1] x [y0, y1].
void append_quad(Scene& scene, double x0, double y0, double x1, double y1, double z, const char* name) {
  append_mesh(scene, {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}}, {{0, 1, 2}, {0, 2, 3}}, name);
}

TEST(ZBufferReference, DepthAndIdOfAFrontoParallelQuadMatchHandValues) {
  Scene scene;
  scene.source = "test";
  append_quad(scene, -10, -10, 10, 10, -4, "far");   // ids 0, 1: covers everything at depth 4
  append_quad(scene, -1, -1, 1, 1, -2, "near");       // ids 2, 3: at depth 2, covers the middle half
  const Frame f = render(scene, forward_camera());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const std::size_t i = f.index(x, y);
      // The near quad spans NDC [-0.5, 0.5]: pixels 16..47 on both axes.
      const bool in_near = x >= 16 && x < 48 && y >= 16 && y < 48;
      const float depth = in_near ? 2.0f : 4.0f;
      EXPECT_NEAR(f.depth[i], depth, depth * 3e-7) << x << "," << y;
      ASSERT_NE(f.id[i], kNoHit);
      EXPECT_EQ(f.id[i] / 2, in_near ? 1u : 0u) << x << "," << y;
    }
}

TEST(ZBufferReference, TiltedPlaneDepthMatchesTheRayIntersection) {
  // Plane through (0, 0, -5) with normal (0.3, 0.4, 1): depth t at a pixel solves n . (t d) = n . p0.
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, 0.4, 1.0)), p0{0, 0, -5};
  const glm::dvec3 u = glm::normalize(glm::cross(n, glm::dvec3(0, 1, 0))), v = glm::cross(n, u);
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {p0 - 200.0 * u - 200.0 * v, p0 + 200.0 * u - 200.0 * v, p0 + 200.0 * u + 200.0 * v, p0 - 200.0 * u + 200.0 * v},
              {{0, 1, 2}, {0, 2, 3}});
  const Camera camera = forward_camera(128, 96, 0.5, 1000);
  const Frame f = render(scene, camera);
  const ViewTransform view = make_view_transform(camera);
  const auto exact_depth = [&](double x, double y) {
    const glm::dvec3 d = view.pixel_ray_direction(0, 0) + x * (view.pixel_ray_direction(1, 0) - view.pixel_ray_direction(0, 0)) +
                         y * (view.pixel_ray_direction(0, 1) - view.pixel_ray_direction(0, 0));
    return glm::dot(n, p0) / glm::dot(n, d);
  };
  // Snapping moves each vertex by at most sqrt(2) * 2^-9 px, which shifts the interpolated plane
  // by at most |grad depth| times that; float32 1/w adds a few ulps.
  const double snap_px = std::sqrt(2.0) * std::ldexp(1.0, -(kDefaultSubpixelBits + 1));
  int covered = 0;
  double worst_ratio = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const double t = exact_depth(x, y);
      const double gradient = std::hypot(exact_depth(x + 1, y) - t, exact_depth(x, y + 1) - t);
      const float got = f.depth[f.index(x, y)];
      ASSERT_TRUE(std::isfinite(got)) << x << "," << y;
      ++covered;
      const double bound = gradient * snap_px + 4e-7 * t;
      worst_ratio = std::max(worst_ratio, std::abs(got - t) / bound);
    }
  EXPECT_EQ(covered, camera.width * camera.height);
  EXPECT_LE(worst_ratio, 1.0);
}

TEST(ZBufferReference, EqualDepthKeepsTheTriangleDrawnFirst) {
  Scene scene;
  scene.source = "test";
  append_quad(scene, -1, -1, 1, 1, -3, "first");
  append_quad(scene, -1, -1, 1, 1, -3, "second");
  const Frame f = render(scene, forward_camera());
  for (std::size_t i = 0; i < f.pixel_count(); ++i)
    if (f.id[i] != kNoHit) {
      EXPECT_LT(f.id[i], 2u);
    }
  EXPECT_GT(covered_pixels(f), 0u);
}

TEST(ZBufferReference, NearerTriangleWinsWhateverTheDrawingOrder) {
  for (bool near_first : {true, false}) {
    Scene scene;
    scene.source = "test";
    append_quad(scene, -1, -1, 1, 1, near_first ? -2 : -3, "a");
    append_quad(scene, -1, -1, 1, 1, near_first ? -3 : -2, "b");
    const Frame f = render(scene, forward_camera());
    const std::uint32_t near_mesh = near_first ? 0 : 1;
    for (std::size_t i = 0; i < f.pixel_count(); ++i)
      if (f.id[i] != kNoHit) {
        ASSERT_EQ(f.id[i] / 2, near_mesh);
      }
  }
}

TEST(ZBufferReference, GroundCrossingTheNearPlaneHasNoHolesOrSpikes) {
  // A floor y = -1 from z = +10 (behind the eye) to z = -60; the near plane cuts it.
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {{-1000, -1, 10}, {1000, -1, 10}, {1000, -1, -60}, {-1000, -1, -60}}, {{0, 1, 2}, {0, 2, 3}});
  const Camera camera = forward_camera(160, 120, 0.1, 100);
  ZBufferStats stats;
  const Frame f = render(scene, camera, CullMode::Off, &stats);
  EXPECT_EQ(stats.primitives.clipped, 2u);
  const ViewTransform view = make_view_transform(camera);
  int mismatches = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const glm::dvec3 d = view.pixel_ray_direction(x, y);
      const double t = d.y < 0 ? -1.0 / d.y : -1.0;  // floor hit at depth t (forward component 1)
      const bool hit = t >= camera.near && t * d.z >= -60.0 && std::abs(t * d.x) <= 1000.0;
      const std::size_t i = f.index(x, y);
      // Rows next to the far edge's horizon may go either way (snapping); count the rest.
      const double far_edge_row = camera.height * 0.5 * (1.0 + 1.0 / 60.0);
      if (std::abs(y + 0.5 - far_edge_row) < 1.0) continue;
      if (hit != (f.id[i] != kNoHit)) ++mismatches;
      if (hit && f.id[i] != kNoHit) {
        EXPECT_NEAR(f.depth[i], t, t * 2e-6) << x << "," << y;
      }
    }
  EXPECT_EQ(mismatches, 0);
}

TEST(ZBufferReference, BackFaceCullingOfAClosedBoxChangesNothingVisible) {
  Scene scene;
  scene.source = "test";
  append_box(scene, {-1, -1, -6}, {1, 1, -4});
  ASSERT_TRUE(scene.meshes[0].report.closed);
  Camera camera = forward_camera(96, 96);
  camera.eye = {1.7, 1.9, 0};
  camera.target = {0, 0, -5};
  ZBufferStats culled_stats, plain_stats;
  const Frame culled = render(scene, camera, CullMode::Auto, &culled_stats);
  const Frame plain = render(scene, camera, CullMode::Off, &plain_stats);
  EXPECT_EQ(culled_stats.primitives.culled_backface, 6u);  // the near, top and right sides face the eye
  EXPECT_EQ(plain_stats.primitives.culled_backface, 0u);
  EXPECT_EQ(culled.id, plain.id);
  EXPECT_EQ(culled.depth, plain.depth);
}

TEST(ZBufferReference, AutomaticCullingIsOffWhenTheEyeIsInsideTheMesh) {
  Scene scene;
  scene.source = "test";
  append_box(scene, {-1, -1, -1}, {1, 1, 1});
  ZBufferStats stats;
  const Frame f = render(scene, forward_camera(), CullMode::Auto, &stats);
  EXPECT_EQ(stats.primitives.culled_backface, 0u);
  EXPECT_EQ(covered_pixels(f), f.pixel_count());  // the inside of the box is all around
}

TEST(ZBufferReference, ForcedCullingInsideAClosedMeshShowsNothing) {
  Scene scene;
  scene.source = "test";
  append_box(scene, {-1, -1, -1}, {1, 1, 1});
  const Frame f = render(scene, forward_camera(), CullMode::On);
  EXPECT_EQ(covered_pixels(f), 0u);
}

TEST(ZBufferReference, TriangleWhollyBehindTheEyeIsRejectedByOutcodes) {
  Scene scene;
  scene.source = "test";
  append_quad(scene, -1, -1, 1, 1, 3, "behind");
  ZBufferStats stats;
  const Frame f = render(scene, forward_camera(), CullMode::Off, &stats);
  EXPECT_EQ(stats.primitives.rejected_outcode, 2u);
  EXPECT_EQ(covered_pixels(f), 0u);
}

TEST(ZBufferReference, CheckerInPerspectiveMatchesTheAnalyticTexture) {
  // A rectangle receding in depth, u across and v along it; 8x8 checker. Texture coordinates come
  // from perspective-correct barycentrics; the analytic answer intersects each pixel ray with the
  // plane. Affine (screen-space) interpolation would be far off, which the test also shows.
  const glm::dvec3 c00{-1, -1, -2}, c10{1, -1, -2}, c11{1, 1, -6}, c01{-1, 1, -6};
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {c00, c10, c11, c01}, {{0, 1, 2}, {0, 2, 3}});
  const std::array<std::array<glm::dvec2, 3>, 2> uv{{{glm::dvec2{0, 0}, {1, 0}, {1, 1}}, {glm::dvec2{0, 0}, {1, 1}, {0, 1}}}};
  const Camera camera = forward_camera(320, 320, 0.5, 50);
  const PreparedView prepared = prepare_view(scene, camera, kDefaultSubpixelBits, CullMode::Off);
  const glm::dvec3 n = glm::normalize(glm::cross(c10 - c00, c01 - c00));
  double worst_uv = 0, worst_affine = 0;
  int parity_mismatch = 0, samples = 0;
  PrimitiveStats stats;
  for (std::uint32_t id = 0; id < 2; ++id) {
    SetupBatch batch;
    const std::size_t count = setup_primitive(scene, prepared, id, batch, stats);
    ASSERT_EQ(count, 1u);
    const TriangleSetup& t = batch[0];
    for_each_covered_pixel(t, prepared.mapping, [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
      const auto b = t.perspective_barycentrics(e0, e1, e2);
      const glm::dvec2 got = b[0] * uv[id][0] + b[1] * uv[id][1] + b[2] * uv[id][2];
      // Affine weights: edge functions alone, mapped back to the original vertex order.
      const double area = static_cast<double>(t.area2);
      const double a0 = static_cast<double>(e0) / area, a1 = static_cast<double>(e1) / area, a2 = static_cast<double>(e2) / area;
      const glm::dvec2 affine = a0 * uv[id][0] + (t.mirrored ? a2 : a1) * uv[id][1] + (t.mirrored ? a1 : a2) * uv[id][2];
      const glm::dvec3 d = prepared.view.pixel_ray_direction(x, y);
      const glm::dvec3 p = d * (glm::dot(n, c00) / glm::dot(n, d));
      const glm::dvec2 exact{glm::dot(p - c00, c10 - c00) / glm::dot(c10 - c00, c10 - c00),
                             glm::dot(p - c00, c01 - c00) / glm::dot(c01 - c00, c01 - c00)};
      worst_uv = std::max({worst_uv, std::abs(got.x - exact.x), std::abs(got.y - exact.y)});
      worst_affine = std::max({worst_affine, std::abs(affine.x - exact.x), std::abs(affine.y - exact.y)});
      const auto parity = [](glm::dvec2 q) { return (int(std::floor(q.x * 8)) + int(std::floor(q.y * 8))) & 1; };
      const double to_line_u = std::abs(exact.x * 8 - std::round(exact.x * 8)), to_line_v = std::abs(exact.y * 8 - std::round(exact.y * 8));
      ++samples;
      if (std::min(to_line_u, to_line_v) > 1e-3 && parity(got) != parity(exact)) ++parity_mismatch;
    });
  }
  EXPECT_GT(samples, 10000);
  EXPECT_LT(worst_uv, 1e-4);
  EXPECT_EQ(parity_mismatch, 0);
  EXPECT_GT(worst_affine, 0.05);  // the negative control: affine interpolation is visibly wrong
}

TEST(ZBufferReference, RejectsSubpixelBitsOutOfRange) {
  Scene scene;
  scene.source = "test";
  append_quad(scene, -1, -1, 1, 1, -3, "q");
  ZBufferOptions options;
  options.subpixel_bits = 17;
  EXPECT_THROW(render_zbuffer_reference(scene, forward_camera(), options), Error);
}

}  // namespace
}  // namespace sightline::raster
