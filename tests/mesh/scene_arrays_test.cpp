// Scenes from arrays a program holds: the same scene as the loader makes from a file, and every
// bad input refused with the mesh's name, leaving the scene as it was.
#include <sightline/scene.hpp>

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include <sightline/error.hpp>
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

const std::vector<glm::dvec3> kSquare{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
const std::vector<Triangle> kTriangles{{0, 1, 2}, {0, 2, 3}};

TEST(SceneArrays, ASceneFromArraysEqualsTheSceneLoadedFromTheSameFile) {
  namespace fs = std::filesystem;
  const fs::path dir = sightline::testing::process_temp_path("sightline_scene_arrays");
  fs::create_directories(dir);
  {
    std::ofstream obj(dir / "square.obj");
    obj << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n";
    std::ofstream json(dir / "scene.json");
    json << R"({"meshes": [{"file": "square.obj", "name": "sq", "transform": {"translate": [1, 2, 3], "scale": 2},
                             "color": [0.5, 0.25, 1], "opacity": 0.5}]})";
  }
  const Scene loaded = load_scene(dir / "scene.json");
  MeshArrays mesh{"sq", kSquare, kTriangles};
  mesh.transform = loaded.meshes[0].transform;
  mesh.color = {0.5f, 0.25f, 1.0f};
  mesh.opacity = 0.5f;
  const Scene made = scene_from_meshes(std::vector<MeshArrays>{mesh}, "made");
  EXPECT_EQ(made.vertices, loaded.vertices);
  EXPECT_EQ(made.triangles, loaded.triangles);
  EXPECT_EQ(made.triangle_mesh, loaded.triangle_mesh);
  EXPECT_EQ(made.meshes[0].color, loaded.meshes[0].color);
  EXPECT_EQ(made.meshes[0].opacity, loaded.meshes[0].opacity);
  EXPECT_EQ(made.meshes[0].report.boundary_edges, loaded.meshes[0].report.boundary_edges);
  EXPECT_EQ(made.bounds.min, loaded.bounds.min);
  EXPECT_EQ(made.bounds.max, loaded.bounds.max);
  EXPECT_EQ(made.source, "made");
  fs::remove_all(dir);
}

TEST(SceneArrays, MeshesGetConsecutiveIds) {
  const MeshArrays a{"a", kSquare, kTriangles};
  MeshArrays b = a;
  b.name = "b";
  b.transform[3] = glm::dvec4(0, 0, -1, 1);
  const Scene scene = scene_from_meshes(std::vector<MeshArrays>{a, b});
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[1].first_triangle, 2u);
  EXPECT_EQ(scene.triangles[2], (Triangle{4, 5, 6}));
  EXPECT_EQ(scene.mesh_of(3).name, "b");
  EXPECT_EQ(scene.vertices[4], glm::dvec3(-1, -1, -1));
}

void expect_refused(const MeshArrays& mesh, const std::string& problem) {
  Scene scene;
  scene.source = "s";
  add_mesh(scene, {"first", kSquare, kTriangles});
  const Scene before = scene;
  try {
    add_mesh(scene, mesh);
    FAIL() << "accepted: " << problem;
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), mesh.name) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument) << e.what();
  }
  EXPECT_EQ(scene.triangles, before.triangles);
  EXPECT_EQ(scene.vertices, before.vertices);
  EXPECT_EQ(scene.meshes.size(), before.meshes.size());
}

TEST(SceneArrays, BadArraysAreRefusedNamingTheMeshAndTheProblem) {
  const std::vector<Triangle> out_of_range{{0, 1, 7}};
  expect_refused({"m", kSquare, out_of_range}, "uses vertex 7");
  std::vector<glm::dvec3> nan = kSquare;
  nan[2].z = std::nan("");
  expect_refused({"m", nan, kTriangles}, "vertex 2 has a non-finite coordinate");
  MeshArrays singular{"m", kSquare, kTriangles};
  singular.transform[2] = glm::dvec4(0.0);
  expect_refused(singular, "singular");
  MeshArrays projective{"m", kSquare, kTriangles};
  projective.transform[0][3] = 0.5;
  expect_refused(projective, "affine");
  MeshArrays dim{"m", kSquare, kTriangles};
  dim.opacity = 2.0f;
  expect_refused(dim, "opacity");
  MeshArrays neon{"m", kSquare, kTriangles};
  neon.color.y = -0.5f;
  expect_refused(neon, "colour");
  MeshArrays overflow{"m", kSquare, kTriangles};
  overflow.transform[0][0] = 1e308;
  overflow.transform[3][0] = 1e308;
  expect_refused(overflow, "not finite after the transform");
}

TEST(SceneArrays, ASceneWithoutTrianglesOrOutOfRangeIsRefused) {
  EXPECT_THROW((void)scene_from_meshes({}, "nothing"), Error);
  const std::vector<glm::dvec3> far{{1e12, 0, 0}, {1e12 + 1e-3, 0, 0}, {1e12, 1e-3, 0}};
  const std::vector<Triangle> one{{0, 1, 2}};
  EXPECT_THROW((void)scene_from_meshes(std::vector<MeshArrays>{{"far", far, one}}, "far away"), Error);
}

}  // namespace
}  // namespace sightline
