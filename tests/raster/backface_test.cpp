// Back-face culling decisions (raster/backface.hpp): the box tests, and the vertex test that lets a
// closed mesh be culled when its box reaches past the near plane but none of its vertices does.
#include <gtest/gtest.h>

#include "mesh/generated_scenes.hpp"
#include "mesh/scene_builder.hpp"
#include "raster/backface.hpp"
#include "raster/primitive_setup.hpp"
#include "raster/render_zbuffer.hpp"

namespace sightline::raster {
namespace {

Scene testing_scene(const std::vector<glm::dvec3>& vertices, const std::vector<Triangle>& triangles) {
  Scene scene;
  scene.source = "test";
  append_mesh(scene, vertices, triangles, "pierced sphere");
  return scene;
}

// A unit sphere seen along the diagonal from 3 units: its box's corner (1, 1, 1) is 1.27 units
// away, the sphere itself 2.
Camera diagonal_camera(double near) {
  Camera camera;
  camera.eye = glm::normalize(glm::dvec3(1, 1, 1)) * 3.0;
  camera.target = {0, 0, 0};
  camera.width = 96;
  camera.height = 96;
  camera.fov_y_deg = 60;
  camera.near = near;
  camera.far = 10;
  return camera;
}

TEST(BackFace, AClosedMeshWhoseBoxButNoVertexReachesPastTheNearPlaneIsCulled) {
  const Scene sphere = make_uv_sphere(24, 48);
  ASSERT_TRUE(sphere.meshes[0].report.closed);
  const Camera camera = diagonal_camera(1.5);
  EXPECT_EQ(decide_culling(sphere, camera, CullMode::Auto)[0], CulledFaces::None);  // the box alone cannot tell
  const PreparedView view = prepare_view(sphere, camera, 8, CullMode::Auto);
  EXPECT_EQ(decide_culling(sphere, camera, CullMode::Auto, view.outcodes)[0], CulledFaces::Back);
  EXPECT_EQ(view.culling[0], CulledFaces::Back);  // what the renderers use

  // Culling hides nothing that was visible.
  ZBufferOptions options;
  options.path = RasterPath::Reference;
  ZBufferStats culled_stats, plain_stats;
  const Frame culled = render_zbuffer(sphere, camera, options, &culled_stats);
  options.cull = CullMode::Off;
  const Frame plain = render_zbuffer(sphere, camera, options, &plain_stats);
  EXPECT_GT(culled_stats.primitives.culled_backface, sphere.triangles.size() / 3);
  EXPECT_EQ(plain_stats.primitives.culled_backface, 0u);
  EXPECT_EQ(culled.id, plain.id);
  EXPECT_EQ(culled.depth, plain.depth);
}

TEST(BackFace, AClosedMeshTheNearPlaneCutsIsNotCulled) {
  const Scene sphere = make_uv_sphere(24, 48);
  const Camera camera = diagonal_camera(2.5);  // the sphere spans depths 2..4
  const PreparedView view = prepare_view(sphere, camera, 8, CullMode::Auto);
  EXPECT_EQ(view.culling[0], CulledFaces::None);
  EXPECT_EQ(decide_culling(sphere, camera, CullMode::On, view.outcodes)[0], CulledFaces::Back);  // asserted by the user
  EXPECT_EQ(decide_culling(sphere, camera, CullMode::Off, view.outcodes)[0], CulledFaces::None);
}

TEST(BackFace, AClosedMeshThatPassesThroughItselfIsNotCulled) {
  // The north pole pulled down through the sphere and out below it: the cone of triangles around
  // it pokes out of the bottom, and from below it shows its back faces, nearer than anything else.
  Scene sphere = make_uv_sphere(24, 48);
  std::vector<glm::dvec3> v = sphere.vertices;
  v[0] = {0.0, -1.6, 0.0};
  const Scene pierced = testing_scene(v, sphere.triangles);
  ASSERT_TRUE(pierced.meshes[0].report.closed && pierced.meshes[0].report.consistently_oriented);
  ASSERT_EQ(pierced.meshes[0].report.self_intersection, SelfIntersection::Found);
  Camera below = diagonal_camera(0.5);
  below.eye = {0.3, -4.0, 0.2};
  const PreparedView view = prepare_view(pierced, below, 8, CullMode::Auto);
  EXPECT_EQ(view.culling[0], CulledFaces::None);

  ZBufferOptions options;
  options.path = RasterPath::Reference;
  const Frame automatic = render_zbuffer(pierced, below, options);
  options.cull = CullMode::Off;
  const Frame all_faces = render_zbuffer(pierced, below, options);
  options.cull = CullMode::On;
  const Frame culled = render_zbuffer(pierced, below, options);
  EXPECT_EQ(automatic.id, all_faces.id);
  EXPECT_NE(culled.id, all_faces.id);  // culling would show what lies behind the cone's back faces
}

}  // namespace
}  // namespace sightline::raster
