// load_scene: transforms (matrix rows as written, T * Rz * Ry * Rx * S), global ids in scene
// order, defaults, relative paths, cameras in file order, and errors with JSON paths.
#include <sightline/scene.hpp>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::TempDir;

// A unit right triangle in z = 0 and an open unit square of two triangles.
const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const std::string kSquareOff = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
// A unit cube, outward-facing quads.
const std::string kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n";

Scene load_one(const TempDir& dir, const std::string& mesh_json) {
  dir.write("tri.obj", kTriangleObj);
  return load_scene(dir.write("scene.json", R"({"meshes": [)" + mesh_json + "]}"));
}

glm::dvec3 world_of_first_vertex_plus(const Scene& s, std::size_t v) {
  return s.vertices[s.meshes[0].first_vertex + v];
}

TEST(SceneLoader, BareMeshFileIsAOneMeshScene) {
  TempDir dir;
  const Scene scene = load_scene(dir.write("square.off", kSquareOff));
  ASSERT_EQ(scene.meshes.size(), 1u);
  const SceneMesh& m = scene.meshes[0];
  EXPECT_EQ(m.name, "square");
  EXPECT_EQ(m.transform, glm::dmat4(1.0));
  EXPECT_EQ(m.report.format, "off");
  EXPECT_EQ(m.report.vertices, 4u);
  EXPECT_EQ(m.report.polygons, 1u);
  EXPECT_EQ(m.report.triangles, 2u);
  EXPECT_EQ(m.report.max_polygon_degree, 4u);
  EXPECT_EQ(m.report.boundary_edges, 4u);
  EXPECT_FALSE(m.report.closed);
  EXPECT_EQ(scene.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_TRUE(scene.cameras.empty());
  EXPECT_EQ(scene.bounds.min, glm::dvec3(0, 0, 0));
  EXPECT_EQ(scene.bounds.max, glm::dvec3(1, 1, 0));
}

TEST(SceneLoader, IdsAreGlobalInSceneOrder) {
  TempDir dir;
  dir.write("tri.obj", kTriangleObj);
  dir.write("square.off", kSquareOff);
  const Scene scene = load_scene(dir.write(
      "scene.json",
      R"({"meshes": [{"file": "square.off"}, {"file": "tri.obj"}, {"file": "square.off", "name": "again"}]})"));
  ASSERT_EQ(scene.meshes.size(), 3u);
  EXPECT_EQ(scene.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {7, 8, 9}, {7, 9, 10}}));
  EXPECT_EQ(scene.triangle_mesh, (std::vector<std::uint32_t>{0, 0, 1, 2, 2}));
  EXPECT_EQ(scene.meshes[1].first_vertex, 4u);
  EXPECT_EQ(scene.meshes[1].vertex_count, 3u);
  EXPECT_EQ(scene.meshes[1].first_triangle, 2u);
  EXPECT_EQ(scene.meshes[1].triangle_count, 1u);
  EXPECT_EQ(scene.meshes[2].first_triangle, 3u);
  EXPECT_EQ(scene.meshes[2].name, "again");
  EXPECT_EQ(scene.meshes[1].name, "tri");
  EXPECT_EQ(&scene.mesh_of(4), &scene.meshes[2]);
}

TEST(SceneLoader, MatrixTransformIsRowsAsWritten) {
  TempDir dir;
  const Scene s = load_one(dir, R"({"file": "tri.obj", "transform": [[0,-1,0,10],[1,0,0,20],[0,0,1,30],[0,0,0,1]]})");
  EXPECT_EQ(world_of_first_vertex_plus(s, 0), glm::dvec3(10, 20, 30));
  EXPECT_EQ(world_of_first_vertex_plus(s, 1), glm::dvec3(10, 21, 30));  // x axis -> y axis
  EXPECT_EQ(world_of_first_vertex_plus(s, 2), glm::dvec3(9, 20, 30));   // y axis -> -x axis
}

TEST(SceneLoader, TrsAppliesScaleThenRotateXThenYThenZThenTranslate) {
  TempDir dir;
  // Scale before rotation: (1,0,0) -> (2,0,0) -> Rz(90) -> (0,2,0).
  Scene s = load_one(dir, R"({"file": "tri.obj", "transform": {"scale": [2,1,1], "rotate_deg": [0,0,90]}})");
  EXPECT_NEAR(glm::length(world_of_first_vertex_plus(s, 1) - glm::dvec3(0, 2, 0)), 0.0, 1e-12);
  // Rx before Ry: (0,1,0) -> Rx(90) -> (0,0,1) -> Ry(90) -> (1,0,0); then translate.
  s = load_one(dir, R"({"file": "tri.obj", "transform": {"rotate_deg": [90,90,0], "translate": [0,0,5]}})");
  EXPECT_NEAR(glm::length(world_of_first_vertex_plus(s, 2) - glm::dvec3(1, 0, 5)), 0.0, 1e-12);
  // Ry before Rz: (1,0,0) -> Ry(90) -> (0,0,-1) -> Rz(90) -> (0,0,-1).
  s = load_one(dir, R"({"file": "tri.obj", "transform": {"rotate_deg": [0,90,90]}})");
  EXPECT_NEAR(glm::length(world_of_first_vertex_plus(s, 1) - glm::dvec3(0, 0, -1)), 0.0, 1e-12);
  // The whole composition against glm.
  s = load_one(dir,
               R"({"file": "tri.obj", "transform": {"translate": [1,2,3], "rotate_deg": [10,20,30], "scale": 3}})");
  const glm::dmat4 I(1.0);
  const glm::dmat4 expected = glm::translate(I, glm::dvec3(1, 2, 3)) *
                              glm::rotate(I, glm::radians(30.0), glm::dvec3(0, 0, 1)) *
                              glm::rotate(I, glm::radians(20.0), glm::dvec3(0, 1, 0)) *
                              glm::rotate(I, glm::radians(10.0), glm::dvec3(1, 0, 0)) * glm::scale(I, glm::dvec3(3));
  EXPECT_EQ(s.meshes[0].transform, expected);
}

TEST(SceneLoader, ReportAndBoundsAreInWorldSpace) {
  TempDir dir;
  dir.write("cube.obj", kCubeObj);
  const Scene s = load_scene(dir.write(
      "scene.json", R"({"meshes": [{"file": "cube.obj", "transform": {"scale": 2, "translate": [10, 0, 0]}}]})"));
  const MeshReport& r = s.meshes[0].report;
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_NEAR(r.signed_volume, 8.0, 1e-9);
  EXPECT_EQ(r.triangles, 12u);
  EXPECT_EQ(s.meshes[0].bounds.min, glm::dvec3(10, 0, 0));
  EXPECT_EQ(s.meshes[0].bounds.max, glm::dvec3(12, 2, 2));
}

TEST(SceneLoader, BoundsCoverOnlyReferencedVertices) {
  TempDir dir;
  const Scene s = load_scene(dir.write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 100 100 100\nf 1 2 3\n"));
  EXPECT_EQ(s.bounds.max, glm::dvec3(1, 1, 0));
  EXPECT_EQ(s.meshes[0].report.unreferenced_vertices, 1u);
}

TEST(SceneLoader, ReadsColourOpacityAndDefaults) {
  TempDir dir;
  Scene s = load_one(dir, R"({"file": "tri.obj", "color": [0.25, 0.5, 1], "opacity": 0.5})");
  EXPECT_EQ(s.meshes[0].color, glm::vec3(0.25f, 0.5f, 1.0f));
  EXPECT_EQ(s.meshes[0].opacity, 0.5f);
  s = load_one(dir, R"({"file": "tri.obj"})");
  EXPECT_EQ(s.meshes[0].color, glm::vec3(0.8f));
  EXPECT_EQ(s.meshes[0].opacity, 1.0f);
  EXPECT_EQ(s.meshes[0].name, "tri");
}

TEST(SceneLoader, ResolvesMeshPathsAgainstTheSceneDirectory) {
  TempDir dir;
  dir.write("meshes/tri.obj", kTriangleObj);
  const auto scene_path = dir.write("scenes/s.json", R"({"meshes": [{"file": "../meshes/tri.obj"}]})");
  const Scene s = load_scene(scene_path);
  EXPECT_EQ(s.meshes[0].file, (dir.path() / "meshes" / "tri.obj").lexically_normal());
  EXPECT_EQ(s.source, scene_path);
}

TEST(SceneLoader, KeepsCamerasInFileOrder) {
  TempDir dir;
  dir.write("tri.obj", kTriangleObj);
  const Scene s = load_scene(dir.write("scene.json", R"({"meshes": [{"file": "tri.obj"}], "cameras": {
      "zeta": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "alpha": {"eye": [5, 0, 0], "target": [0, 0, 0], "width": 32, "height": 16}}})"));
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.cameras[0].name, "zeta");
  EXPECT_EQ(s.cameras[1].name, "alpha");
  EXPECT_EQ(s.cameras[1].spec.camera.eye, glm::dvec3(5, 0, 0));
  EXPECT_TRUE(s.cameras[1].spec.has_size);
  EXPECT_FALSE(s.cameras[0].spec.has_size);
}

TEST(SceneLoader, ReportsJsonSyntaxErrorsWithLineAndColumn) {
  TempDir dir;
  const auto path = dir.write("scene.json", "{\n  \"meshes\": [\n    {\"file\": \"tri.obj\",}\n  ]\n}\n");
  SL_EXPECT_ERROR_KIND(load_scene(path), ErrorKind::FileFormat,
                       path.string() + ": line 3, column 24: JSON syntax error");
}

TEST(SceneLoader, ReportsWrongTypesWithTheirJsonPath) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj"}, {"file": "tri.obj", "opacity": "half"})"),
                       ErrorKind::FileFormat, "scene.json: meshes[1].opacity: expected a number, got string");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": 7})"), ErrorKind::FileFormat,
                       "meshes[0].file: expected a string, got number");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "color": [1, 0]})"), ErrorKind::FileFormat,
                       "meshes[0].color: expected 3 numbers, got 2");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "color": [1, 1.5, 0]})"), ErrorKind::FileFormat,
                       "meshes[0].color[1]: 1.5 is outside [0, 1]");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "opacity": 2})"), ErrorKind::FileFormat,
                       "meshes[0].opacity: 2 is outside [0, 1]");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "transform": "identity"})"), ErrorKind::FileFormat,
                       "meshes[0].transform: expected a 4x4 array of rows or an object");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0]]})"),
                       ErrorKind::FileFormat, "meshes[0].transform: expected 4 rows of 4 numbers, got 3 rows");
  SL_EXPECT_ERROR_KIND(
      load_one(dir, R"({"file": "tri.obj", "transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,"x",1]]})"),
      ErrorKind::FileFormat, "meshes[0].transform[3][2]: expected a number, got string");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "transform": {"scale": "big"}})"), ErrorKind::FileFormat,
                       "meshes[0].transform.scale: expected an array of 3 numbers, got string");
  dir.write("tri.obj", kTriangleObj);
  SL_EXPECT_ERROR_KIND(
      load_scene(dir.write("s.json", R"({"meshes": [{"file": "tri.obj"}], "cameras": {"top": {"eye": [0, 0]}}})")),
      ErrorKind::FileFormat, "s.json: cameras.top.eye: expected 3 numbers, got 2");
  SL_EXPECT_ERROR_KIND(load_scene(dir.write("s.json", R"({"meshes": {"file": "tri.obj"}})")), ErrorKind::FileFormat,
                       "s.json: meshes: expected an array, got object");
}

TEST(SceneLoader, RejectsUnknownKeysAtEveryLevel) {
  TempDir dir;
  dir.write("tri.obj", kTriangleObj);
  SL_EXPECT_ERROR_KIND(load_scene(dir.write("s.json", R"({"meshes": [{"file": "tri.obj"}], "camera": {}})")),
                       ErrorKind::FileFormat, "s.json: unknown top-level key 'camera' (expected meshes or cameras)");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "colour": [1, 1, 1]})"), ErrorKind::FileFormat,
                       "meshes[0]: unknown key 'colour' (expected file, name, transform, color or opacity)");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "transform": {"rotate": [0, 0, 90]}})"),
                       ErrorKind::FileFormat,
                       "meshes[0].transform: unknown key 'rotate' (expected translate, rotate_deg or scale)");
}

TEST(SceneLoader, RejectsAKeyWrittenTwice) {
  TempDir dir;
  dir.write("tri.obj", kTriangleObj);
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj"}, {"file": "tri.obj", "opacity": 0.5, "opacity": 1})"),
                       ErrorKind::FileFormat, "scene.json: meshes[1]: the key 'opacity' appears twice in one object");
  SL_EXPECT_ERROR_KIND(
      load_scene(dir.write("s.json", R"({"meshes": [{"file": "tri.obj"}], "cameras": {"top": {"eye": [0, 0, 1], "eye": [0, 0, 2]}}})")),
      ErrorKind::FileFormat, "s.json: cameras.top: the key 'eye' appears twice");
  SL_EXPECT_ERROR_KIND(load_scene(dir.write("s.json", R"({"meshes": [{"file": "tri.obj"}], "meshes": []})")),
                       ErrorKind::FileFormat, "s.json: the key 'meshes' appears twice");
  // The same key in different objects is fine.
  EXPECT_EQ(load_scene(dir.write("s.json", R"({"meshes": [{"file": "tri.obj"}, {"file": "tri.obj"}]})")).meshes.size(), 2u);
}

TEST(SceneLoader, RejectsSingularNonAffineAndNonFiniteTransforms) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "transform": {"scale": [1, 0, 1]}})"),
                       ErrorKind::FileFormat, "meshes[0].transform: the matrix is singular (determinant 0)");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "transform": [[1,0,0,0],[0,1,0,0],[1,1,0,0],[0,0,0,1]]})"),
                       ErrorKind::FileFormat, "the matrix is singular");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]})"),
                       ErrorKind::FileFormat, "meshes[0].transform: the last row must be [0, 0, 0, 1]");
  SL_EXPECT_ERROR_KIND(load_one(dir, R"({"file": "tri.obj", "transform": {"translate": [1e400, 0, 0]}})"),
                       ErrorKind::FileFormat, "scene.json: JSON number overflow parsing '1e400'");
}

TEST(SceneLoader, RejectsEmptyAndMissingMeshLists) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(load_scene(dir.write("a.json", R"({"meshes": []})")), ErrorKind::FileFormat,
                       "a.json: meshes: the scene lists no meshes");
  SL_EXPECT_ERROR_KIND(load_scene(dir.write("b.json", R"({"cameras": {}})")), ErrorKind::FileFormat,
                       "b.json: missing required key 'meshes'");
  SL_EXPECT_ERROR_KIND(load_scene(dir.write("c.json", R"({"meshes": [{}]})")), ErrorKind::FileFormat,
                       "c.json: meshes[0]: missing required key 'file'");
}

TEST(SceneLoader, MissingMeshNamesBothSceneAndMesh) {
  TempDir dir;
  const auto path = dir.write("scene.json", R"({"meshes": [{"file": "gone.ply"}]})");
  SL_EXPECT_ERROR_KIND(load_scene(path), ErrorKind::FileIo,
                       path.string() + ": meshes[0].file: mesh file 'gone.ply' not found (looked for " +
                           (dir.path() / "gone.ply").string() + ")");
}

// A folder, and a symbolic link loop, are named as such (they were "no extension" and a raw
// filesystem_error without the scene's name).
TEST(SceneLoader, AMeshThatIsAFolderOrALinkLoopIsNamedAsSuch) {
  TempDir dir;
  const auto folder = dir.write("folder.json", R"({"meshes": [{"file": "."}]})");
  SL_EXPECT_ERROR_KIND(load_scene(folder), ErrorKind::FileIo, folder.string() + ": meshes[0].file: mesh file '.' is a directory");
  std::filesystem::create_symlink("l2.obj", dir.path() / "l1.obj");
  std::filesystem::create_symlink("l1.obj", dir.path() / "l2.obj");
  const auto loop = dir.write("loop.json", R"({"meshes": [{"file": "l1.obj"}]})");
  SL_EXPECT_ERROR_KIND(load_scene(loop), ErrorKind::FileIo, loop.string() + ": meshes[0].file: mesh file 'l1.obj' cannot be opened");
  SL_EXPECT_ERROR_KIND(load_scene(dir.path() / "l1.obj"), ErrorKind::FileIo, "cannot open: Too many levels of symbolic links");
}

TEST(SceneLoader, MeshErrorsNameTheMeshFile) {
  TempDir dir;
  const auto mesh = dir.write("broken.obj", "v 0 0 0\nf 1 1\n");
  SL_EXPECT_ERROR_KIND(load_scene(dir.write("scene.json", R"({"meshes": [{"file": "broken.obj"}]})")),
                       ErrorKind::FileFormat, mesh.string() + ": line 2: face 0 has 2 vertices");
}

}  // namespace
}  // namespace sightline
