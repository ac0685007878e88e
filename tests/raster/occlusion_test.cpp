// Occlusion culling of clusters against the per-pixel truth: a cluster's screen reach holds every
// pixel its vertices project to and bounds their 1/w; clusters behind a wall are culled and the
// frame is bit-identical to the reference; coincident and barely-behind surfaces are never culled.
// That every other scene's frame stays bit-identical with the test forced on is checked in
// zbuffer_fast_test.cpp.
#include <cmath>
#include <cstring>
#include <random>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "mesh/generated_scenes.hpp"
#include "raster/clusters.hpp"
#include "raster/occlusion.hpp"
#include "raster/primitive_setup.hpp"
#include "raster/render_zbuffer.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raster {
namespace {

using sightline::testing::append_mesh;

// A square wall of 2 n^2 triangles in the plane z = z0, [-h, h]^2, facing +z.
void append_wall(Scene& scene, int n, double h, double z0, const std::string& name = "wall") {
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back({-h + 2 * h * i / n, -h + 2 * h * j / n, z0});
  const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  append_mesh(scene, v, t, name);
}

void append_sphere(Scene& scene, glm::dvec3 centre, double radius, int rings) {
  const Scene sphere = make_uv_sphere(rings, 2 * rings);
  std::vector<glm::dvec3> v;
  for (const glm::dvec3& p : sphere.vertices) v.push_back(centre + radius * p);
  append_mesh(scene, v, sphere.triangles, "sphere");
}

Camera front_camera(int width = 320, int height = 240) {
  Camera camera;
  camera.eye = {0.1, 0.2, 6.0};
  camera.target = {0, 0, 0};
  camera.width = width;
  camera.height = height;
  camera.fov_y_deg = 40.0;
  return camera;
}

std::size_t pixels_differing(const Frame& a, const Frame& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    n += a.id[i] != b.id[i] || std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)) != 0;
  return n;
}

struct Rendered {
  Frame frame;
  ZBufferStats stats;
};

Rendered render_with(const Scene& scene, const Camera& camera, const ClusterSet* clusters, OcclusionMode mode,
                     RasterPath path = RasterPath::Fast, RasterIsa isa = RasterIsa::Auto) {
  ZBufferOptions options;
  options.path = path;
  options.isa = isa;
  options.clusters = clusters;
  options.occlusion = mode;
  Rendered r;
  r.frame = render_zbuffer(scene, camera, options, &r.stats);
  return r;
}

TEST(Occlusion, ClustersBehindAWallAreCulledAndTheFrameIsUnchanged) {
  Scene scene;
  // Spheres first: lower ids than the wall, so the reference draws them before it.
  for (int k = 0; k < 3; ++k) append_sphere(scene, {-1.0 + k, 0.1 * k, -2.0 - k}, 0.8, 40);
  append_wall(scene, 32, 2.5, 0.0);
  const ClusterSet clusters = build_clusters(scene);
  const Camera camera = front_camera(160, 120);  // small enough for Auto: 1/8 triangle per pixel drawn
  const Rendered reference = render_with(scene, camera, nullptr, OcclusionMode::Off, RasterPath::Reference);
  for (const OcclusionMode mode : {OcclusionMode::Auto, OcclusionMode::Always}) {
    const Rendered fast = render_with(scene, camera, &clusters, mode);
    EXPECT_EQ(pixels_differing(fast.frame, reference.frame), 0u);
    EXPECT_TRUE(fast.frame.color == reference.frame.color);
    const ClusterStats& c = fast.stats.clusters;
    EXPECT_GT(c.occluders, 0u);
    // The wall's 2048 triangles are 16 clusters; the spheres' 3 x 3200 (75) lie wholly behind it
    // (their front halves, about 38, survive the normal cones).
    EXPECT_GE(c.occlusion_culled, 30u);
    EXPECT_EQ(fast.stats.primitives.triangles_in, scene.triangles.size());
    EXPECT_LT(fast.stats.primitives.rasterized, reference.stats.primitives.rasterized);
  }
  // Off: nothing is tested.
  const Rendered off = render_with(scene, camera, &clusters, OcclusionMode::Off);
  EXPECT_EQ(off.stats.clusters.occluders, 0u);
  EXPECT_EQ(off.stats.clusters.occlusion_culled, 0u);
}

TEST(Occlusion, SurfacesCoincidentWithOrJustBehindTheOccludersAreNeverCulled) {
  // The nearest wall (drawn first as the occluder) has the larger ids; a copy with smaller ids
  // exactly on it wins every exact tie in the reference, and one 1e-7 behind it (within the depth
  // test's tie bound) is decided plane by plane. Culling either would change the frame.
  for (const double behind : {0.0, 1e-7, 1e-5}) {
    Scene scene;
    append_wall(scene, 16, 2.5, -behind, "copy");
    append_wall(scene, 8, 2.5, 0.0, "wall");
    append_sphere(scene, {0, 0, -2}, 1.0, 30);
    const ClusterSet clusters = build_clusters(scene);
    const Camera camera = front_camera();
    const Rendered reference = render_with(scene, camera, nullptr, OcclusionMode::Off, RasterPath::Reference);
    const Rendered fast = render_with(scene, camera, &clusters, OcclusionMode::Always);
    EXPECT_EQ(pixels_differing(fast.frame, reference.frame), 0u) << behind;
    EXPECT_GT(fast.stats.clusters.occlusion_culled, 0u) << behind;  // the sphere still is
    std::size_t copy_pixels = 0;
    for (const std::uint32_t id : reference.frame.id) copy_pixels += id < 512;
    if (behind == 0.0) {
      EXPECT_GT(copy_pixels, 1000u);  // the copy owns the ties
    }
  }
}

TEST(Occlusion, AClusterReachHoldsEveryVertexPixelBeyondTheNearPlaneAndBoundsItsInverseDepth) {
  const Scene soup = sightline::testing::random_soup(11, 2000);
  const ClusterSet clusters = build_clusters(soup);
  int bounded = 0, straddling = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const Camera camera = sightline::testing::random_camera(seed, 200 + 7 * static_cast<int>(seed), 150);
    const PreparedView prepared = prepare_view(soup, camera, 8, CullMode::Off);
    const ViewTransform& view = prepared.view;
    for (const Cluster& c : clusters.clusters) {
      const ClusterReach reach = cluster_reach(c, view);
      bounded += reach.bounded;
      straddling += !reach.bounded;
      for (std::uint32_t w = c.first_word; w < c.first_word + c.word_count; ++w)
        for (int b = 0; b < 64; ++b) {
          if (!(clusters.words[w].bits >> b & 1)) continue;
          const Triangle& t = soup.triangles[64 * clusters.words[w].word + static_cast<std::uint32_t>(b)];
          for (int k = 0; k < 3; ++k) {
            const ClipPoint p = view.to_clip(soup.vertices[t[k]]);
            EXPECT_GE(p.w, reach.nearest_w);
            if (reach.bounded) {
              ASSERT_GT(p.w, view.near);
              EXPECT_LE(1.0 / p.w, reach.nearest_inv_w);
            } else if (p.w <= view.near) {
              continue;  // clipped away: only its part beyond the near plane can be drawn
            }
            const double px = (p.x / p.w + 1.0) * 0.5 * view.width - 0.5, py = (1.0 - p.y / p.w) * 0.5 * view.height - 0.5;
            // Inside the image, the vertex's pixel is in the rectangle (outside, clamped to it).
            if (px >= 0 && px <= view.width - 1) {
              EXPECT_LE(reach.x0, std::floor(px));
              EXPECT_GE(reach.x1, std::ceil(px));
            }
            if (py >= 0 && py <= view.height - 1) {
              EXPECT_LE(reach.y0, std::floor(py));
              EXPECT_GE(reach.y1, std::ceil(py));
            }
          }
        }
    }
  }
  EXPECT_GT(bounded, 50);
  EXPECT_GT(straddling, 10);  // boxes reaching the near plane: their part beyond it
}

TEST(Occlusion, AutoSkipsTheTestForALoneConvexObjectAndRunsItBehindAWall) {
  // Enough triangles per pixel (57,600, half drawn, at 320x240), so the estimate decides.
  Scene sphere;
  append_sphere(sphere, {0, 0, 0}, 1.5, 120);
  const ClusterSet alone = build_clusters(sphere);
  const Rendered lone = render_with(sphere, front_camera(320, 240), &alone, OcclusionMode::Auto);
  EXPECT_EQ(lone.stats.clusters.occluders, 0u) << lone.stats.clusters.hidden_estimate;
  EXPECT_GT(lone.stats.clusters.hidden_estimate, 0.0);  // computed: the triangle gate let it through
  EXPECT_LT(lone.stats.clusters.hidden_estimate, kAutoHiddenShare);
  Scene walled;
  for (int k = 0; k < 6; ++k) append_sphere(walled, {0.3 * k - 0.8, 0, -1.0 - 0.5 * k}, 0.9, 40);
  append_wall(walled, 32, 3.0, 0.5);
  const ClusterSet behind = build_clusters(walled);
  const Rendered hidden = render_with(walled, front_camera(320, 240), &behind, OcclusionMode::Auto);
  EXPECT_GT(hidden.stats.clusters.occluders, 0u);
  EXPECT_GT(hidden.stats.clusters.occlusion_culled, 100u);
  const Rendered reference = render_with(walled, front_camera(320, 240), nullptr, OcclusionMode::Off, RasterPath::Reference);
  EXPECT_EQ(pixels_differing(hidden.frame, reference.frame), 0u);
  // The same scene in a larger image: too few triangles per pixel for the test to pay.
  EXPECT_EQ(render_with(walled, front_camera(1280, 960), &behind, OcclusionMode::Auto).stats.clusters.occluders, 0u);
}

// Walls at random places and angles among spheres and a soup, seen from random cameras, some
// inside the scene (clusters reaching the near plane) and some grazing the walls.
Scene layered_scene(unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Scene scene;
  for (int k = 0; k < 4; ++k) append_sphere(scene, {2 * unit(random), 2 * unit(random), -2 + unit(random)}, 0.6, 24);
  for (int k = 0; k < 3; ++k) {
    Scene wall;
    append_wall(wall, 12, 1.5 + unit(random), 0.0);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(unit(random), unit(random), 4.0));
    const glm::dvec3 side = glm::normalize(glm::cross(axis, {0.3, 1.0, 0.1})), up = glm::cross(axis, side);
    const glm::dvec3 at(unit(random), unit(random), 0.5 * unit(random) + 1.0);
    std::vector<glm::dvec3> v;
    for (const glm::dvec3& p : wall.vertices) v.push_back(at + p.x * side + p.y * up + p.z * axis);
    append_mesh(scene, v, wall.triangles, "wall");
  }
  const Scene soup = sightline::testing::random_soup(seed, 300);
  append_mesh(scene, soup.vertices, soup.triangles, "soup");
  return scene;
}

TEST(Occlusion, RandomLayeredScenesGiveTheReferenceFrameWhateverIsCulled) {
  std::uint64_t culled = 0, occluded_runs = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Scene scene = layered_scene(seed);
    const ClusterSet clusters = build_clusters(scene);
    std::mt19937 random(seed + 100);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int view = 0; view < 4; ++view) {
      Camera camera = front_camera(160 + 37 * view, 120 + 11 * view);
      camera.eye = {unit(random), unit(random), view == 3 ? 0.8 : 5.0 + 2 * unit(random)};  // the last one inside
      camera.target = {0.5 * unit(random), 0.5 * unit(random), -2.0};
      const Rendered reference = render_with(scene, camera, nullptr, OcclusionMode::Off, RasterPath::Reference);
      // Every instruction set: each tile kernel leaves the occluders' block bounds.
      for (const RasterIsa isa : {RasterIsa::Scalar, RasterIsa::Avx2, RasterIsa::Avx512}) {
        if (!isa_supported(isa)) continue;
        const Rendered fast = render_with(scene, camera, &clusters, OcclusionMode::Always, RasterPath::Fast, isa);
        EXPECT_EQ(pixels_differing(fast.frame, reference.frame), 0u)
            << "seed " << seed << " view " << view << " " << isa_name(isa);
        EXPECT_EQ(fast.stats.primitives.triangles_in, reference.stats.primitives.triangles_in);
        culled += fast.stats.clusters.occlusion_culled;
        occluded_runs += fast.stats.clusters.occlusion_culled > 0;
      }
    }
  }
  EXPECT_GT(occluded_runs, 10u);
  EXPECT_GT(culled, 100u);
}

// The margins with real numbers: a patch on a wall, drawn alone as the occluder, is hidden only
// when it is clearly behind; coincident or a hair in front (within the depth test's tie bound,
// where the reference decides exactly) it is kept.
TEST(Occlusion, APatchOnTheOccluderIsHiddenOnlyWhenClearlyBehindIt) {
  Scene wall;
  append_wall(wall, 4, 2.5, 0.0);
  Camera camera = front_camera();
  camera.eye = {0.0, 0.0, 6.0};  // square on: the patch's box has one depth (a tilted one spans a range)
  ZBufferOptions options;
  const Frame occluders = render_zbuffer(wall, camera, options);
  OccluderDepth depth;
  build_occluder_depth(occluders, depth);
  const PreparedView prepared = prepare_view(wall, camera, options.subpixel_bits, CullMode::Off);
  // Negative: behind the wall. The margins are 2^-15 of the depth (1.8e-4 here).
  for (const double offset : {-1e-2, -1e-3, -1e-4, -1e-7, 0.0, 1e-7, 1e-4}) {
    Scene patch;
    append_wall(patch, 8, 0.5, offset);
    const ClusterSet set = build_clusters(patch);
    bool hidden = true;
    for (const Cluster& c : set.clusters) hidden = hidden && cluster_hidden(cluster_reach(c, prepared.view), depth);
    EXPECT_EQ(hidden, offset <= -1e-3) << offset;
  }
}

TEST(Occlusion, AnEmptyOccluderBlockHoldsNothingBack) {
  Frame frame = make_frame(20, 10);
  for (std::size_t i = 0; i < frame.pixel_count(); ++i) {
    frame.depth[i] = 2.0f;
    frame.id[i] = 0;
  }
  frame.depth[frame.index(19, 9)] = std::numeric_limits<float>::infinity();  // one empty pixel, last block
  OccluderDepth depth;
  build_occluder_depth(frame, depth);
  ASSERT_EQ(depth.block_columns, 3);
  ASSERT_EQ(depth.block_rows, 2);
  EXPECT_GT(depth.block_inv_w[0], 0.49);
  EXPECT_LT(depth.block_inv_w[0], 0.5);
  EXPECT_EQ(depth.block_inv_w[5], 0.0);
  EXPECT_EQ(depth.tile_inv_w[0], 0.0);
  ClusterReach reach;
  reach.bounded = true;
  reach.nearest_inv_w = 0.25;  // depth 4: behind
  reach.x0 = reach.y0 = 0;
  reach.x1 = 7;
  reach.y1 = 7;
  EXPECT_TRUE(cluster_hidden(reach, depth));
  reach.x1 = 19;  // reaches the block with the empty pixel
  reach.y1 = 9;
  EXPECT_FALSE(cluster_hidden(reach, depth));
  reach.x1 = reach.y1 = 7;
  reach.nearest_inv_w = 0.5;  // as near as the occluder: a tie, never culled
  EXPECT_FALSE(cluster_hidden(reach, depth));
}

}  // namespace
}  // namespace sightline::raster
