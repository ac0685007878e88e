// Every scene in data/ (all its cameras and a ring of sphere views): every rasterizing method has
// zero error pixels against the ray caster, and depths agree to 1e-6.
#include <filesystem>
#include <gtest/gtest.h>

#include "check/check_views.hpp"
#include "check/frame_comparison.hpp"
#include "mesh/camera_fit.hpp"
#include <sightline/scene.hpp>
#include "raster/depth_sort.hpp"
#include "raster/render_zbuffer.hpp"
#include "raster/scanline_surfaces.hpp"
#include "raster/warnock.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::check {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> data_scenes() {
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::recursive_directory_iterator(sightline::testing::data_dir()))
    if (entry.path().extension() == ".json" && entry.path().filename() == "scene.json") scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

void expect_no_errors(const Scene& scene, const raycast::RayCaster& caster, const Camera& camera, const std::string& what) {
  const Frame reference = caster.render(camera);
  const std::pair<const char*, Frame> methods[] = {
      {"zbuffer", raster::render_zbuffer_reference(scene, camera, {})},
      {"depthsort", raster::render_depth_sort(scene, camera, {})},
      {"scanline", raster::render_scanline(scene, camera, {})},
      {"warnock", raster::render_warnock(scene, camera, {})}};
  for (const auto& [name, frame] : methods) {
    const FrameComparison c = compare_frames(scene, camera, frame, reference, kDefaultSubpixelBits, caster.local_origin());
    EXPECT_EQ(c.stats.all().error, 0u) << name << ", " << what << (c.errors.empty() ? "" : ": " + c.errors[0].reason);
    EXPECT_LT(c.stats.depth_rel_max, 1e-6) << name << ", " << what;
    EXPECT_GT(c.stats.covered_reference, 0u) << what;
  }
}

TEST(DataAgreement, EveryMethodHasNoErrorPixelsOnEveryDataSceneAndCamera) {
  const auto scenes = data_scenes();
  ASSERT_FALSE(scenes.empty());
  for (const fs::path& path : scenes) {
    const Scene scene = load_scene(path);
    const raycast::RayCaster caster(scene);
    for (const NamedCamera& named : scene.cameras)
      expect_no_errors(scene, caster, resolve_camera(named.spec, scene.bounds, named.name), path.string() + " camera " + named.name);
    int k = 0;
    for (const Camera& camera : sphere_views(scene.bounds, 6, 320, 240))
      expect_no_errors(scene, caster, camera, path.string() + " sphere view " + std::to_string(k++));
  }
}

}  // namespace
}  // namespace sightline::check
