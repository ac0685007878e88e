// `sightline render --wireframe`: the overlay changes only covered pixels' colour, never depth or
// ids, and reports its counters.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "raster/image_io.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::app {
namespace {

namespace fs = std::filesystem;

TEST(RenderWireframe, OverlaysCoveredPixelsOnlyAndReportsIt) {
  const fs::path dir = sightline::testing::process_temp_path("sightline_render_wireframe");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = (sightline::testing::data_dir() / "default" / "scene.json").string();
  const auto plain = sightline::testing::run_sightline(
      {"render", scene, "--width", "320", "--height", "180", "--aov", (dir / "plain.exr").string()});
  const auto wire = sightline::testing::run_sightline({"render", scene, "--width", "320", "--height", "180", "--wireframe",
                                                       "--aov", (dir / "wire.exr").string(), "--stats",
                                                       (dir / "stats.json").string()});
  ASSERT_EQ(plain.status, 0) << plain.err;
  ASSERT_EQ(wire.status, 0) << wire.err;
  const Frame a = raster::read_aov_exr(dir / "plain.exr"), b = raster::read_aov_exr(dir / "wire.exr");
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.depth, b.depth);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    if (a.color[i] == b.color[i]) continue;
    ++changed;
    EXPECT_NE(a.id[i], kNoHit) << "pixel " << i << " has no triangle but was drawn on";
  }
  EXPECT_GT(changed, 1000u);
  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(dir / "stats.json"));
  EXPECT_GT(stats.at("wireframe").at("triangles").get<int>(), 100);
  EXPECT_GE(stats.at("wireframe").at("pixels").get<std::size_t>(), changed);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sightline::app
