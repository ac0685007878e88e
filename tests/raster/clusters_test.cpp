// Clusters against the per-triangle decisions they stand for: a cluster culled as outside the
// view holds only triangles the reference set-up turns into nothing, one culled as turned away
// only triangles back-face culling skips; on spheres, soups and far from the origin, from outside
// and inside. That whole frames stay bit-identical is tested in zbuffer_fast_test.cpp.
#include <algorithm>
#include <cstring>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "mesh/generated_scenes.hpp"
#include "raster/clusters.hpp"
#include "raster/primitive_setup.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raster {
namespace {

Scene moved(Scene scene, const glm::dvec3& offset) {
  for (glm::dvec3& v : scene.vertices) v += offset;
  for (SceneMesh& m : scene.meshes) {
    m.bounds.min += offset;
    m.bounds.max += offset;
  }
  scene.bounds.min += offset;
  scene.bounds.max += offset;
  return scene;
}

Camera moved(Camera camera, const glm::dvec3& offset) {
  camera.eye += offset;
  camera.target += offset;
  return camera;
}

std::vector<std::uint32_t> ids_of(const ClusterSet& set, const Cluster& c) {
  std::vector<std::uint32_t> ids;
  for (std::uint32_t w = c.first_word; w < c.first_word + c.word_count; ++w)
    for (int b = 0; b < 64; ++b)
      if (set.words[w].bits >> b & 1) ids.push_back(64 * set.words[w].word + static_cast<std::uint32_t>(b));
  return ids;
}

TEST(Clusters, HoldEveryTriangleOnceWithItsOwnMeshInsideTheirBoxes) {
  Scene scene = make_uv_sphere(40, 80);
  sightline::testing::append_box(scene, {2, 2, 2}, {3, 3, 3});
  const Scene soup = sightline::testing::random_soup(3, 1000);
  // Clusters follow Scene::triangle_mesh (what the set-up's culling reads), not the meshes'
  // triangle ranges, which a hand-built scene may leave inconsistent.
  Scene unranged = scene;
  for (SceneMesh& m : unranged.meshes) m.first_triangle = m.triangle_count = 0;
  for (const Scene* s : {static_cast<const Scene*>(&scene), &soup, static_cast<const Scene*>(&unranged)}) {
    const ClusterSet set = build_clusters(*s);
    ASSERT_EQ(set.triangle_count, s->triangles.size());
    std::vector<int> seen(s->triangles.size(), 0);
    for (const Cluster& c : set.clusters) {
      const std::vector<std::uint32_t> ids = ids_of(set, c);
      EXPECT_EQ(ids.size(), c.triangle_count);
      EXPECT_LE(c.triangle_count, kClusterSize);
      EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
      for (const std::uint32_t id : ids) {
        ++seen[id];
        EXPECT_EQ(s->triangle_mesh[id], c.mesh);
        for (int v = 0; v < 3; ++v)
          for (int a = 0; a < 3; ++a) {
            const double x = s->vertices[s->triangles[id][v]][a];
            EXPECT_LE(c.box_min[a], x);
            EXPECT_GE(c.box_max[a], x);
          }
      }
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(seen.size()));
  }
}

TEST(Clusters, AreTheSameAtAnyThreadCount) {
  const Scene scene = make_sphere_scene(50'000);
  const auto build_at = [&](std::size_t threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return build_clusters(scene);
  };
  const ClusterSet one = build_at(1), two = build_at(2);
  ASSERT_EQ(one.clusters.size(), two.clusters.size());
  ASSERT_EQ(one.words.size(), two.words.size());
  EXPECT_EQ(std::memcmp(one.clusters.data(), two.clusters.data(), one.clusters.size() * sizeof(Cluster)), 0);
  for (std::size_t w = 0; w < one.words.size(); ++w) {
    EXPECT_EQ(one.words[w].word, two.words[w].word);
    EXPECT_EQ(one.words[w].bits, two.words[w].bits);
  }
}

// Every culled cluster of every view holds only triangles the reference would skip, and every
// cluster said to face the eye only triangles it would not cull. Returns the clusters culled by
// each test.
std::pair<int, int> expect_culled_clusters_hold_nothing_drawn(const Scene& scene, const Camera& camera, CullMode cull,
                                                              const std::string& what) {
  const ClusterSet set = build_clusters(scene);
  const PreparedView culled = prepare_view(scene, camera, 8, cull);
  const PreparedView unculled = prepare_view(scene, camera, 8, CullMode::Off);
  int outside = 0, away = 0;
  for (const Cluster& c : set.clusters) {
    if (cluster_outside_view(c, culled.view)) {
      ++outside;
      for (const std::uint32_t id : ids_of(set, c)) {
        SetupBatch batch;
        PrimitiveStats stats;
        EXPECT_EQ(setup_primitive(scene, unculled, id, batch, stats), 0u) << what << ": triangle " << id << " outside";
      }
    } else if (cluster_turned_away(c, culled.view.eye, culled.culling[c.mesh])) {
      ++away;
      for (const std::uint32_t id : ids_of(set, c)) {
        const Triangle& t = scene.triangles[id];
        const double f = facing(scene.vertices[t[0]], scene.vertices[t[1]], scene.vertices[t[2]], camera.eye);
        EXPECT_TRUE(is_culled(culled.culling[c.mesh], f)) << what << ": triangle " << id << " facing " << f;
      }
    } else if (cluster_turned_towards(c, culled.view.eye, culled.culling[c.mesh])) {
      for (const std::uint32_t id : ids_of(set, c)) {
        const Triangle& t = scene.triangles[id];
        const double f = facing(scene.vertices[t[0]], scene.vertices[t[1]], scene.vertices[t[2]], camera.eye);
        EXPECT_FALSE(is_culled(culled.culling[c.mesh], f)) << what << ": triangle " << id << " facing " << f;
      }
    }
  }
  return {outside, away};
}

TEST(Clusters, CulledOnesHoldOnlyTrianglesTheReferenceSkips) {
  const Scene sphere = make_uv_sphere(60, 120);
  const Scene soup = sightline::testing::random_soup(5, 3000);
  const glm::dvec3 far_away{1e5, -2e5, 3e5};
  const Scene far_sphere = moved(sphere, far_away);
  int outside = 0, away = 0;
  for (unsigned seed = 1; seed <= 24; ++seed) {
    const Camera camera = sightline::testing::random_camera(seed, 160, 120);
    for (const CullMode cull : {CullMode::Auto, CullMode::On}) {
      const auto [o1, a1] = expect_culled_clusters_hold_nothing_drawn(sphere, camera, cull, fmt::format("sphere, seed {}", seed));
      const auto [o2, a2] = expect_culled_clusters_hold_nothing_drawn(soup, camera, cull, fmt::format("soup, seed {}", seed));
      const auto [o3, a3] = expect_culled_clusters_hold_nothing_drawn(far_sphere, moved(camera, far_away), cull,
                                                                      fmt::format("far sphere, seed {}", seed));
      outside += o1 + o2 + o3;
      away += a1 + a2 + a3;
    }
  }
  EXPECT_GT(outside, 100);  // the test is not vacuous
  EXPECT_GT(away, 100);
}

TEST(Clusters, ASphereFromOutsideLosesMostOfItsBackToItsConesAndAllWhenBehindTheEye) {
  const Scene sphere = make_uv_sphere(200, 400);
  const ClusterSet set = build_clusters(sphere);
  Camera camera;
  camera.eye = {0.3, 0.4, 4.0};
  camera.target = {0, 0, 0};
  camera.width = 640;
  camera.height = 480;
  const PreparedView view = prepare_view(sphere, camera, 8, CullMode::Auto);
  std::vector<std::uint64_t> drawn, facing;
  ClusterCulling c = cull_clusters(set, view.view, view.culling, drawn, facing);
  EXPECT_EQ(c.clusters, set.clusters.size());
  // From 4 radii away 5/8 of the sphere's area faces away; clusters on the rim are kept.
  EXPECT_GT(static_cast<double>(c.backface_culled), 0.45 * static_cast<double>(c.clusters));
  EXPECT_LT(static_cast<double>(c.backface_culled), 0.625 * static_cast<double>(c.clusters));
  EXPECT_EQ(c.frustum_culled, 0u);
  std::uint64_t bits = 0;
  for (const std::uint64_t w : drawn) bits += static_cast<std::uint64_t>(__builtin_popcountll(w));
  EXPECT_EQ(bits, sphere.triangles.size() - c.triangles_backface);
  // Many drawn clusters face the eye for sure (all but a wide rim), and only drawn ones.
  EXPECT_GT(static_cast<double>(c.facing), 0.4 * static_cast<double>(c.clusters - c.backface_culled));
  for (std::size_t w = 0; w < drawn.size(); ++w) EXPECT_EQ(facing[w] & ~drawn[w], 0u) << w;

  camera.target = {0.3, 0.4, 8.0};  // looking away
  const PreparedView away = prepare_view(sphere, camera, 8, CullMode::Auto);
  c = cull_clusters(set, away.view, away.culling, drawn, facing);
  EXPECT_EQ(c.frustum_culled, c.clusters);
  EXPECT_EQ(std::count(drawn.begin(), drawn.end(), 0u), static_cast<long>(drawn.size()));
}

TEST(Clusters, ADegenerateTriangleLeavesItsClusterWithoutACone) {
  const Scene scene = sightline::testing::scene_from_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}},
                                                               {{0, 1, 2}, {0, 1, 3}});
  const ClusterSet set = build_clusters(scene);
  ASSERT_EQ(set.clusters.size(), 1u);
  EXPECT_LE(set.clusters[0].cone_cos, 0.0f);
  EXPECT_FALSE(cluster_turned_away(set.clusters[0], {0, 0, -5}, CulledFaces::Back));
  const Scene flat = sightline::testing::scene_from_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  const ClusterSet one = build_clusters(flat);
  EXPECT_GT(one.clusters[0].cone_cos, 0.99f);
  EXPECT_TRUE(cluster_turned_away(one.clusters[0], {0.2, 0.2, -5}, CulledFaces::Back));
  EXPECT_FALSE(cluster_turned_away(one.clusters[0], {0.2, 0.2, 5}, CulledFaces::Back));
  EXPECT_TRUE(cluster_turned_away(one.clusters[0], {0.2, 0.2, 5}, CulledFaces::Front));
  EXPECT_TRUE(cluster_turned_towards(one.clusters[0], {0.2, 0.2, 5}, CulledFaces::Back));
  EXPECT_FALSE(cluster_turned_towards(one.clusters[0], {0.2, 0.2, -5}, CulledFaces::Back));
  EXPECT_FALSE(cluster_turned_towards(set.clusters[0], {0.2, 0.2, 5}, CulledFaces::Back));
  EXPECT_FALSE(cluster_turned_away(one.clusters[0], {0.2, 0.2, -5}, CulledFaces::None));
}

}  // namespace
}  // namespace sightline::raster
