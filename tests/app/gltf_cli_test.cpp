// The sightline command on glTF scenes: info lists each placed primitive with its ids and the
// notes, render takes a glTF camera by name (size from its aspect ratio), check agrees.
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

#include "raster/image_io.hpp"
#include "tests/mesh/mesh_test_util.hpp"
#include "tests/support/gltf_builder.hpp"
#include "tests/support/run_cli.hpp"

namespace sightline::app {
namespace {

using sightline::testing::GltfBuilder;
using sightline::testing::run_sightline;
using sightline::testing::TempDir;

// Two unit cubes (one mesh, two nodes: 12 triangles each) and a line primitive, a camera "overview"
// on a node at (1, 1, 8) looking down -z with aspect ratio 2.
std::string two_cubes_glb() {
  GltfBuilder b;
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 8; ++i) corners.push_back({(i & 4) ? 1 : 0, (i & 2) ? 1 : 0, (i & 1) ? 1 : 0});
  const int positions = b.add_positions(corners);
  const int indices = b.add_indices(std::vector<std::uint16_t>{0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                                                               2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3});
  const int mesh = b.add_mesh({GltfBuilder::primitive(positions, indices),
                               GltfBuilder::primitive(positions, -1, sightline::testing::kModeLines)},
                              "cube");
  b.doc["cameras"] = {{{"type", "perspective"},
                       {"name", "overview"},
                       {"perspective", {{"yfov", 0.6}, {"znear", 1}, {"zfar", 20}, {"aspectRatio", 2.0}}}}};
  b.set_scene({b.add_node({{"name", "left"}, {"mesh", mesh}}),
               b.add_node({{"name", "right"}, {"mesh", mesh}, {"translation", {1.5, 0, 0}}}),
               b.add_node({{"camera", 0}, {"translation", {1.25, 0.5, 8}}})});
  return b.glb();
}

TEST(GltfCli, InfoListsEachPlacedPrimitiveWithItsIdRangeAndTheNotes) {
  TempDir dir;
  const auto path = dir.write("cubes.glb", two_cubes_glb());
  const auto r = run_sightline({"info", path.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("mesh 'left/cube/primitive 0' (" + path.string() + ", glb)\n  ids 0..11: 8 vertices"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("mesh 'right/cube/primitive 0' (" + path.string() + ", glb)\n  ids 12..23: 8 vertices"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("notes:\n  " + path.string() + ": meshes[0].primitives[1]: mode LINES skipped"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("cameras: overview"), std::string::npos) << r.out;
}

TEST(GltfCli, RenderTakesAGltfCameraByNameWithItsAspectRatio) {
  TempDir dir;
  const auto path = dir.write("cubes.glb", two_cubes_glb());
  const auto aov = dir.path() / "f.exr";
  const auto r = run_sightline({"render", path.string(), "--camera", "overview", "--aov", aov.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const Frame f = raster::read_aov_exr(aov.string());
  EXPECT_EQ(f.width, 1024);
  EXPECT_EQ(f.height, 512);
  // The camera sits between the cubes: the left cube left of centre, the right one right of it.
  const std::uint32_t left = f.id[f.index(400, 256)], right = f.id[f.index(624, 256)];
  EXPECT_LT(left, 12u);
  EXPECT_GE(right, 12u);
  EXPECT_LT(right, 24u);
  EXPECT_EQ(f.id[f.index(512, 256)], kNoHit);  // the gap between them
  const auto missing = run_sightline({"render", path.string(), "--camera", "nope", "--aov", aov.string()});
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("nope: no such camera file, and the scene has no camera of that name"), std::string::npos);
}

TEST(GltfCli, CheckFindsNoErrorPixelsOnAGltfScene) {
  TempDir dir;
  const auto path = dir.write("cubes.glb", two_cubes_glb());
  const auto r = run_sightline({"check", path.string(), "--camera", "overview", "--width", "256", "--height", "128",
                                "--methods", "zbuffer,bsp"});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
}

}  // namespace
}  // namespace sightline::app
