// The all-hits caster against exact ray-triangle coverage, and its composite against the primary
// caster's colours on opaque scenes.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/exact_predicates.hpp"
#include "mesh/camera_fit.hpp"
#include <sightline/scene.hpp>
#include "core/composite.hpp"
#include "core/shading.hpp"
#include "raycast/all_hits.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::raycast {
namespace {

// 30 large random triangles through the box [-1, 1]^3: several layers on most pixel rays.
Scene large_soup() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (std::uint32_t i = 0; i < 30; ++i) {
    for (int k = 0; k < 3; ++k) v.push_back({u(rng), u(rng), u(rng)});
    t.push_back({3 * i, 3 * i + 1, 3 * i + 2});
  }
  return testing::scene_from_triangles(v, t);
}

TEST(AllHits, GathersExactlyTheTrianglesThePixelRayCrosses) {
  const Scene scene = large_soup();
  const AllHitsCaster caster(scene);
  const Camera camera = frame_bounds(scene.bounds, 32, 24);
  const ViewTransform view = make_view_transform(camera);
  std::size_t compared = 0, layers = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      std::set<std::uint32_t> inside, touching;
      for (std::uint32_t t = 0; t < scene.triangles.size(); ++t) {
        const Triangle& tri = scene.triangles[t];
        const RayCoverage c = pixel_ray_coverage(view, x, y, scene.vertices[tri[0]], scene.vertices[tri[1]],
                                                           scene.vertices[tri[2]]);
        if (c == RayCoverage::Inside) inside.insert(t);
        if (c == RayCoverage::OnBoundary) touching.insert(t);
      }
      std::set<std::uint32_t> found;
      double previous = 0.0;
      for (const LayerHit& h : caster.hits(view, x, y)) {
        EXPECT_TRUE(found.insert(h.id).second) << "each primitive once";
        EXPECT_GE(h.depth, previous) << "nearest first";
        previous = h.depth;
      }
      // Float32 geometry may gain or lose a hit within its precision of an edge; nothing else.
      const auto near_edge = [&](std::uint32_t t) {
        const Triangle& tri = scene.triangles[t];
        for (int e = 0; e < 3; ++e)
          if (pixel_centre_near_segment(view, x, y, scene.vertices[tri[e]], scene.vertices[tri[(e + 1) % 3]], 1e-3))
            return true;
        return false;
      };
      for (const std::uint32_t t : inside)
        EXPECT_TRUE(found.count(t) || near_edge(t)) << "pixel " << x << "," << y << " missed triangle " << t;
      for (const std::uint32_t t : found)
        EXPECT_TRUE(inside.count(t) || touching.count(t) || near_edge(t)) << "pixel " << x << "," << y << " hit " << t;
      compared += inside.size();
      layers += found.size();
    }
  EXPECT_GT(compared, 200u);
  EXPECT_NEAR(double(layers), double(compared), 0.01 * double(compared));
}

TEST(AllHits, OpaqueCompositeIsThePrimaryCastersColour) {
  Scene scene = load_scene(testing::data_dir() / "default" / "scene.json");
  for (SceneMesh& m : scene.meshes) m.opacity = 1.0f;
  const AllHitsCaster all(scene);
  const RayCaster primary(scene);
  const Camera camera = resolve_camera(scene.cameras[0].spec, scene.bounds, "main", 320, 180);
  const Frame a = all.render(camera), b = primary.render(camera);
  std::size_t same = 0, equal_colour = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    if (a.id[i] != b.id[i]) continue;
    ++same;
    equal_colour += a.color[i] == b.color[i];
  }
  EXPECT_GT(same, a.pixel_count() * 99 / 100);
  EXPECT_EQ(equal_colour, same);
}

TEST(AllHits, TranslucentLayersBlendBackToFront) {
  // Two parallel quads in front of an opaque one, seen straight on: the composite is
  // over(over(opaque, far translucent), near translucent) exactly.
  Scene scene;
  scene.source = "layers";
  const auto quad = [&](double z, glm::vec3 colour, float opacity, const char* name) {
    testing::append_mesh(scene, {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}}, {{0, 1, 2}, {0, 2, 3}}, name, colour, opacity);
  };
  quad(-2.0, {0.9f, 0.1f, 0.1f}, 1.0f, "back");
  quad(-1.0, {0.1f, 0.9f, 0.1f}, 0.5f, "middle");
  quad(0.0, {0.1f, 0.1f, 0.9f}, 0.25f, "front");
  Camera camera;
  camera.eye = {0.0, 0.0, 3.0};
  camera.target = {0.0, 0.0, 0.0};
  camera.width = camera.height = 16;
  camera.near = 0.5;
  camera.far = 10.0;
  const AllHitsCaster caster(scene);
  const Frame f = caster.render(camera);
  const std::size_t centre = f.index(8, 8);
  glm::vec3 c = shade_primitive(scene, 0, camera.eye);
  c = composite_over(c, shade_primitive(scene, 2, camera.eye), 0.5f);
  c = composite_over(c, shade_primitive(scene, 4, camera.eye), 0.25f);
  EXPECT_EQ(f.color[centre], c);  // the frame keeps the composite in linear light
  EXPECT_EQ(f.id[centre] / 2, 2u);  // the nearest quad
}

}  // namespace
}  // namespace sightline::raycast
