// The painter against the ray caster, per pixel: zero error pixels on every data/ scene.
#include <filesystem>
#include <gtest/gtest.h>

#include "app/check/check_views.hpp"
#include "app/check/frame_comparison.hpp"
#include "bsp/build_tree.hpp"
#include "bsp/render_painter.hpp"
#include "mesh/camera_fit.hpp"
#include "mesh/scene_loader.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::bsp {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> data_scenes() {
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::recursive_directory_iterator(sightline::testing::data_dir()))
    if (entry.path().filename() == "scene.json") scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

void expect_no_errors(const Scene& scene, const BspTree& tree, const raycast::RayCaster& caster, const Camera& camera,
                      const std::string& what) {
  const Frame reference = caster.render(camera);
  const Frame method = render_painter(scene, tree, camera, {});
  const check::FrameComparison c =
      check::compare_frames(scene, camera, method, reference, raster::kDefaultSubpixelBits, caster.local_origin());
  EXPECT_EQ(c.stats.all().error, 0u) << what << (c.errors.empty() ? "" : ": " + c.errors[0].reason);
  EXPECT_LT(c.stats.depth_rel_max, 1e-6) << what;
  EXPECT_GT(c.stats.covered_reference, 0u) << what;
}

TEST(RenderPainter, NoErrorPixelsOnEveryDataSceneAndCamera) {
  const auto scenes = data_scenes();
  ASSERT_FALSE(scenes.empty());
  for (const fs::path& path : scenes) {
    const Scene scene = load_scene(path);
    const BspTree tree = build_tree(scene, {});
    const raycast::RayCaster caster(scene);
    for (const NamedCamera& named : scene.cameras)
      expect_no_errors(scene, tree, caster, resolve_camera(named.spec, scene.bounds, named.name),
                       path.string() + " camera " + named.name);
    int k = 0;
    for (const Camera& camera : check::sphere_views(scene.bounds, 6, 320, 240))
      expect_no_errors(scene, tree, caster, camera, path.string() + " sphere view " + std::to_string(k++));
  }
}

}  // namespace
}  // namespace sightline::bsp
