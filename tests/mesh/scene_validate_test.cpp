// validate_scene: a scene whose tables disagree with each other (as hand-made C++ scenes or
// crafted scene bytes with a good checksum can) is refused with the reason, before any layer
// builds on it: Embree's geometries come from the mesh ranges, culling from the bounds.
#include <sightline/scene.hpp>

#include <gtest/gtest.h>
#include <limits>

#include <sightline/error.hpp>

#include "mesh/generated_scenes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

// Two meshes, so that ranges can disagree.
Scene two_meshes() { return load_scene(testing::data_dir() / "default" / "scene.json"); }

void expect_refused(const Scene& scene, const std::string& reason) {
  try {
    validate_scene(scene);
    ADD_FAILURE() << "accepted a scene that should say " << reason;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
  // The same tables as bytes with a good checksum: refused as corrupted, not rendered.
  try {
    (void)scene_from_bytes(scene_to_bytes(scene), "crafted");
    ADD_FAILURE() << "scene bytes accepted a scene that should say " << reason;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::FileFormat) << e.what();
    EXPECT_NE(std::string(e.what()).find("corrupted: "), std::string::npos) << e.what();
  }
}

TEST(SceneValidate, TheTablesMustAgree) {
  const Scene good = two_meshes();
  ASSERT_GE(good.meshes.size(), 2u);
  EXPECT_NO_THROW(validate_scene(good));
  Scene s = good;
  s.meshes[0].triangle_count = 0;  // mesh 0's triangles in no range
  expect_refused(s, "the meshes' ranges hold");
  s = good;
  s.meshes[1].first_triangle -= 1;  // a triangle of mesh 0 in mesh 1's range
  s.meshes[1].triangle_count += 1;
  s.meshes[0].triangle_count -= 1;
  expect_refused(s, "belongs to mesh 0");
  s = good;
  s.meshes[1].first_vertex += 1;  // its first triangle uses a vertex before its range
  s.meshes[1].vertex_count -= 1;
  expect_refused(s, "outside the mesh's vertices");
}

TEST(SceneValidate, ValuesMustBeInRange) {
  const Scene good = two_meshes();
  Scene s = good;
  s.vertices[s.triangles[0][0]].x = 1e300;
  expect_refused(s, "beyond the supported range");
  s = good;
  s.meshes[0].color.y = std::numeric_limits<float>::quiet_NaN();
  expect_refused(s, "colour component nan");
  s = good;
  s.meshes[1].color.x = 2.0f;
  expect_refused(s, "colour component 2");
  s = good;
  s.meshes[0].transform[3][0] = std::numeric_limits<double>::infinity();
  expect_refused(s, "non-finite transform");
}

TEST(SceneValidate, BoundsMustHoldTheVertices) {
  const Scene good = two_meshes();
  Scene s = good;
  s.bounds.max.x = s.bounds.min.x;  // a sliver
  expect_refused(s, "outside the scene's bounds");
  s = good;
  s.bounds.max = glm::dvec3(1e300);
  expect_refused(s, "the scene's bounds reach beyond");
  s = good;
  s.meshes[1].bounds.min.z = std::numeric_limits<double>::quiet_NaN();
  expect_refused(s, "outside the bounds of mesh");
  s = good;
  s.meshes[0].bounds.min -= glm::dvec3(1.0);  // the mesh's bounds, larger than the scene's
  expect_refused(s, "reaches outside the scene's bounds");
}

}  // namespace
}  // namespace sightline
