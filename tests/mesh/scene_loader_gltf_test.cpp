// load_scene with glTF input: a bare .gltf/.glb is a whole scene (meshes, colours, opacities,
// cameras, notes), and a scene JSON entry naming one adds all its meshes under its transform.
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tuple>

#include <sightline/scene.hpp>
#include "tests/support/gltf_builder.hpp"
#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::GltfBuilder;
using testing::TempDir;

// A unit quad facing +z, placed plainly at x = 0 and mirrored in x at x = 5 (two instances of one
// mesh), in a translucent material; a line primitive beside it; and a camera looking at it.
GltfBuilder two_quads() {
  GltfBuilder b;
  const int positions = b.add_positions({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const int indices = b.add_indices(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3});
  b.doc["materials"] = {
      {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 0.5}}}}, {"alphaMode", "BLEND"}}};
  const int mesh = b.add_mesh({GltfBuilder::primitive(positions, indices, testing::kModeTriangles, 0),
                               GltfBuilder::primitive(positions, -1, testing::kModeLines)},
                              "quad");
  b.doc["cameras"] = {
      {{"type", "perspective"}, {"name", "look"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 100}}}}};
  b.set_scene({b.add_node({{"name", "plain"}, {"mesh", mesh}}),
               b.add_node({{"name", "mirror"}, {"mesh", mesh}, {"translation", {5, 0, 0}}, {"scale", {-1, 1, 1}}}),
               b.add_node({{"camera", 0}, {"translation", {2, 0.5, 10}}})});
  return b;
}

glm::dvec3 normal_of(const Scene& scene, std::uint32_t id) {
  const Triangle& t = scene.triangles[id];
  return glm::cross(scene.vertices[t[1]] - scene.vertices[t[0]], scene.vertices[t[2]] - scene.vertices[t[0]]);
}

TEST(SceneLoaderGltf, BareGlbIsAWholeSceneWithMaterialsCamerasAndNotes) {
  TempDir dir;
  const auto path = dir.write("quads.glb", two_quads().glb());
  const Scene scene = load_scene(path);
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[0].name, "plain/quad/primitive 0");
  EXPECT_EQ(scene.meshes[1].name, "mirror/quad/primitive 0");
  for (const SceneMesh& m : scene.meshes) {
    EXPECT_EQ(m.file, path);
    EXPECT_EQ(m.color, glm::vec3(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(m.opacity, 0.5f);
    EXPECT_EQ(m.report.format, "glb");
    EXPECT_EQ(m.report.vertices, 4u);
    EXPECT_EQ(m.report.polygons, 2u);
    EXPECT_EQ(m.report.triangles, 2u);
    EXPECT_EQ(m.report.max_polygon_degree, 3u);
    EXPECT_EQ(m.report.boundary_edges, 4u);
    EXPECT_TRUE(m.report.consistently_oriented);
  }
  // Ids in traversal order; world positions; the mirrored copy still faces +z.
  EXPECT_EQ(scene.meshes[0].first_triangle, 0u);
  EXPECT_EQ(scene.meshes[1].first_triangle, 2u);
  EXPECT_EQ(scene.triangle_count(), 4u);
  // Where each came from in the file: (node, mesh, primitive), for renderers that write those.
  EXPECT_EQ(std::tuple(scene.meshes[0].gltf_node, scene.meshes[0].gltf_mesh, scene.meshes[0].gltf_primitive), std::tuple(0, 0, 0));
  EXPECT_EQ(std::tuple(scene.meshes[1].gltf_node, scene.meshes[1].gltf_mesh, scene.meshes[1].gltf_primitive), std::tuple(1, 0, 0));
  EXPECT_TRUE(scene.triangle_face.empty());  // glTF faces are triangles: face id == primitive id
  EXPECT_EQ(scene.vertices[scene.meshes[1].first_vertex + 1], glm::dvec3(4, 0, 0));
  for (std::uint32_t id = 0; id < 4; ++id) EXPECT_GT(normal_of(scene, id).z, 0.0) << id;
  // The camera by name; the skipped line primitive as a note naming the file.
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_EQ(scene.cameras[0].name, "look");
  EXPECT_EQ(scene.cameras[0].spec.camera.eye, glm::dvec3(2, 0.5, 10));
  ASSERT_FALSE(scene.notes.empty());
  EXPECT_EQ(scene.notes[0], path.string() + ": meshes[0].primitives[1]: mode LINES skipped (only triangles are drawn)");
}

TEST(SceneLoaderGltf, SceneEntryAddsEveryGltfMeshUnderItsTransformAndOverridesOnlyWhatItSets) {
  TempDir dir;
  dir.write("parts/quads.gltf", two_quads().gltf());
  dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const Scene scene = load_scene(dir.write("scene.json", R"({"meshes": [
      {"file": "parts/quads.gltf", "name": "tiles", "transform": {"translate": [0, 0, -3]}, "color": [0, 1, 0]},
      {"file": "tri.obj"}]})"));
  ASSERT_EQ(scene.meshes.size(), 3u);
  EXPECT_EQ(scene.meshes[0].name, "tiles/plain/quad/primitive 0");
  EXPECT_EQ(scene.meshes[1].name, "tiles/mirror/quad/primitive 0");
  EXPECT_EQ(scene.meshes[2].name, "tri");
  EXPECT_EQ(scene.meshes[2].first_triangle, 4u);
  // The entry's transform on top of the node's: T(0,0,-3) * T(5,0,0) * S(-1,1,1).
  EXPECT_EQ(scene.vertices[scene.meshes[1].first_vertex + 1], glm::dvec3(4, 0, -3));
  EXPECT_EQ(scene.meshes[0].color, glm::vec3(0, 1, 0));  // the entry's colour
  EXPECT_EQ(scene.meshes[0].opacity, 0.5f);              // the material's alpha: the entry sets none
  EXPECT_TRUE(scene.cameras.empty());                    // a scene file's cameras are its own
  EXPECT_EQ(scene.notes.size(), 1u);
}

TEST(SceneLoaderGltf, ErrorsInAReferencedGltfNameThatFile) {
  TempDir dir;
  GltfBuilder b = two_quads();
  b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  const auto gltf = dir.write("bad.gltf", b.gltf());
  SL_EXPECT_ERROR(load_scene(dir.write("scene.json", R"({"meshes": [{"file": "bad.gltf"}]})")),
                  gltf.string() + ": requires the extension KHR_draco_mesh_compression");
  SL_EXPECT_ERROR(load_scene(gltf), gltf.string() + ": requires the extension KHR_draco_mesh_compression");
  try {
    (void)load_scene(gltf);
    ADD_FAILURE() << "expected a sightline::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::FileFormat) << e.what();
  }
}

TEST(SceneLoaderGltf, AGltfWhoseBufferFileLeavesItsFolderIsRefusedByDefault) {
  TempDir dir;
  const GltfBuilder b = two_quads();
  dir.write("outside.bin", b.bin);
  const auto gltf = dir.write("scene/m.gltf", b.gltf_external("../outside.bin"));
  SL_EXPECT_ERROR(load_scene(dir.write("scene.json", R"({"meshes": [{"file": "scene/m.gltf"}]})")),
                  gltf.string() + ": buffer 0's uri '../outside.bin' leaves the glTF's folder");
  SL_EXPECT_ERROR(load_scene(gltf), gltf.string() + ": buffer 0's uri '../outside.bin' leaves the glTF's folder");
}

}  // namespace
}  // namespace sightline
