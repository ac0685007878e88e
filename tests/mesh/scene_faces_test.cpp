// File face ids: every polygon of a mesh file is a run of consecutive primitive ids, meshes in
// scene order, and the mapping survives bytes and is checked by validate_scene.
#include <gtest/gtest.h>

#include <sightline/error.hpp>
#include <sightline/scene.hpp>

#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::TempDir;

// A triangle, a quad, a pentagon and another triangle: 1 + 2 + 3 + 1 triangles.
constexpr const char* kPolygons =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nv 3.5 1 0\nv 2.5 2 0\nv 2 1 0\n"
    "f 1 2 3\nf 1 2 3 4\nf 5 6 7 8 9\nf 2 5 9\n";

TEST(SceneFaces, EachPolygonIsARunOfConsecutiveTriangles) {
  TempDir dir;
  const Scene scene = load_scene(dir.write("polygons.obj", kPolygons));
  ASSERT_EQ(scene.triangle_count(), 7u);
  EXPECT_EQ(scene.face_count(), 4u);
  EXPECT_EQ(scene.triangle_face, (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 2, 3}));
  EXPECT_EQ(face_triangles(scene, 0), std::pair(0u, 1u));
  EXPECT_EQ(face_triangles(scene, 1), std::pair(1u, 3u));
  EXPECT_EQ(face_triangles(scene, 2), std::pair(3u, 6u));
  EXPECT_EQ(face_triangles(scene, 3), std::pair(6u, 7u));
  for (std::uint32_t f = 0; f < scene.face_count(); ++f) {
    const auto [first, end] = face_triangles(scene, f);
    for (std::uint32_t t = first; t < end; ++t) EXPECT_EQ(scene.face_of(t), f);
  }
  EXPECT_THROW(face_triangles(scene, 4), Error);
}

TEST(SceneFaces, TriangleOnlyScenesKeepNoTableAndFaceIdsAreTriangleIds) {
  TempDir dir;
  const Scene scene = load_scene(dir.write("tris.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n"));
  EXPECT_TRUE(scene.triangle_face.empty());
  EXPECT_EQ(scene.face_count(), 2u);
  EXPECT_EQ(scene.face_of(1), 1u);
  EXPECT_EQ(face_triangles(scene, 1), std::pair(1u, 2u));
}

TEST(SceneFaces, FaceIdsRunOnAcrossMeshesWhicheverComesFirst) {
  TempDir dir;
  dir.write("polygons.obj", kPolygons);
  dir.write("tris.obj", "v 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\nf 1 2 3\nf 2 4 3\n");
  // Triangles first: the table starts when the polygons arrive, with the earlier faces filled in.
  const Scene a = load_scene(dir.write("a.json", R"({"meshes": [{"file": "tris.obj"}, {"file": "polygons.obj"}]})"));
  EXPECT_EQ(a.triangle_face, (std::vector<std::uint32_t>{0, 1, 2, 3, 3, 4, 4, 4, 5}));
  // Polygons first: the triangles after them continue the count.
  const Scene b = load_scene(dir.write("b.json", R"({"meshes": [{"file": "polygons.obj"}, {"file": "tris.obj"}]})"));
  EXPECT_EQ(b.triangle_face, (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 2, 3, 4, 5}));
  EXPECT_EQ(b.face_count(), 6u);
  // Arrays appended afterwards are faces too.
  Scene c = b;
  const std::vector<glm::dvec3> v{{0, 0, 2}, {1, 0, 2}, {0, 1, 2}};
  const std::vector<Triangle> t{{0, 1, 2}};
  add_mesh(c, MeshArrays{.name = "more", .vertices = v, .triangles = t});
  EXPECT_EQ(c.face_count(), 7u);
  EXPECT_EQ(c.face_of(9), 6u);
  EXPECT_NO_THROW(validate_scene(c));
}

TEST(SceneFaces, BytesKeepTheTableAndValidateRefusesABrokenOne) {
  TempDir dir;
  const Scene scene = load_scene(dir.write("polygons.obj", kPolygons));
  const Scene back = scene_from_bytes(scene_to_bytes(scene));
  EXPECT_EQ(back.triangle_face, scene.triangle_face);

  Scene short_table = scene;
  short_table.triangle_face.pop_back();
  EXPECT_THROW(validate_scene(short_table), Error);
  Scene skips = scene;
  skips.triangle_face[3] = 3;  // face 2 skipped
  try {
    validate_scene(skips);
    FAIL() << "a face table that skips a face was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 3 is given face 3 after face 1"), std::string::npos) << e.what();
  }
  Scene backwards = scene;
  backwards.triangle_face[2] = 0;
  EXPECT_THROW(validate_scene(backwards), Error);
}

}  // namespace
}  // namespace sightline
