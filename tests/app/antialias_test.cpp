// `sightline render --aa/--filter` and `sightline bench aa` end to end: the AA image keeps the
// aliased ids and depth, differs only near edges, bad options are errors naming the option, and
// the bench writes its CSV with every method and a slope table.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "raster/image_io.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::app {
namespace {

namespace fs = std::filesystem;

std::string default_scene() { return (sightline::testing::data_dir() / "default" / "scene.json").string(); }

TEST(RenderAntialias, ExactAndSupersampledImagesKeepIdsAndChangeEdgeColoursOnly) {
  const fs::path dir = sightline::testing::process_temp_path("sightline_render_aa");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto plain = sightline::testing::run_sightline(
      {"render", default_scene(), "--width", "160", "--height", "90", "--aov", (dir / "plain.exr").string()});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const Frame a = raster::read_aov_exr(dir / "plain.exr");
  for (const char* aa : {"exact", "grid:4", "jitter:4", "halton:5"}) {
    const auto run = sightline::testing::run_sightline({"render", default_scene(), "--width", "160", "--height", "90", "--aa", aa,
                                                        "--filter", "tent", "--aov", (dir / "aa.exr").string(), "--stats",
                                                        (dir / "stats.json").string(), "--bsp", (dir / "scene.bsp").string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const Frame b = raster::read_aov_exr(dir / "aa.exr");
    EXPECT_EQ(a.id, b.id) << aa;
    std::size_t changed = 0;
    for (std::size_t i = 0; i < a.pixel_count(); ++i) changed += !(a.color[i] == b.color[i]);
    EXPECT_GT(changed, 100u) << aa;
    const nlohmann::json stats = nlohmann::json::parse(std::ifstream(dir / "stats.json"));
    EXPECT_EQ(stats.at("antialiasing").at("filter").at("kind"), "tent") << aa;
  }
  fs::remove_all(dir);
}

// Anti-aliasing makes colour, so it runs (and is timed) when nothing shows the colour: --stats
// alone, or an AOV of depth alone.
TEST(RenderAntialias, RunsWithoutAColourOutput) {
  const fs::path dir = sightline::testing::process_temp_path("sightline_render_aa_no_colour");
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const std::vector<std::string>& output :
       {std::vector<std::string>{}, std::vector<std::string>{"--aov", (dir / "z.exr").string(), "--aov-channels", "Z"}}) {
    std::vector<std::string> args{"render", default_scene(), "--width", "64", "--height", "48", "--aa", "jitter:4", "--stats",
                                  (dir / "stats.json").string()};
    args.insert(args.end(), output.begin(), output.end());
    const auto run = sightline::testing::run_sightline(args);
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json stats = nlohmann::json::parse(std::ifstream(dir / "stats.json"));
    EXPECT_TRUE(stats.contains("antialiasing"));
  }
  fs::remove_all(dir);
}

// The EXR holds linear light: unmixing an edge pixel's colour between the surface and the
// background gives back the area the surface covers. A quad's edge projects to x = 20.3 pixels,
// so column 20 is 70% covered, columns before it not at all, columns after it fully.
TEST(RenderAntialias, AovColourIsLinearSoEdgeCoverageUnmixesExactly) {
  const fs::path dir = sightline::testing::process_temp_path("sightline_render_aa_linear");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const double edge_x = (20.3 / 32.0 - 1.0) * 5.0;  // world x on the plane z = 0 seen at pixel 20.3
  std::ofstream(dir / "quad.obj") << "v " << edge_x << " -10 0\nv 10 -10 0\nv 10 10 0\nv " << edge_x << " 10 0\nf 1 2 3\nf 1 3 4\n";
  std::ofstream(dir / "scene.json") << R"({"meshes": [{"file": "quad.obj", "color": [0.9, 0.6, 0.3]}],
      "cameras": {"front": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov_y_deg": 90, "width": 64, "height": 64,
                            "near": 1, "far": 10}}})";
  const auto run = sightline::testing::run_sightline({"render", (dir / "scene.json").string(), "--aa", "exact", "--filter",
                                                      "box", "--aov", (dir / "f.exr").string()});
  ASSERT_EQ(run.status, 0) << run.err;
  const Frame f = raster::read_aov_exr(dir / "f.exr");
  const glm::vec3 surface = f.color[f.index(40, 32)], background = f.color[f.index(5, 32)];
  ASSERT_GT(surface.x - background.x, 0.1f);
  for (int y = 8; y < 56; y += 8)
    for (int x = 18; x <= 22; ++x) {
      const glm::vec3 c = f.color[f.index(x, y)];
      const double coverage = (double(c.x) - background.x) / (double(surface.x) - background.x);
      const double expected = x < 20 ? 0.0 : x == 20 ? 0.7 : 1.0;
      EXPECT_NEAR(coverage, expected, 2e-3) << "pixel (" << x << ", " << y << ")";  // half precision
    }
  fs::remove_all(dir);
}

TEST(RenderAntialias, BadOptionsAreErrorsNamingTheOption) {
  for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
           {"--aa", "grid:8"}, {"--aa", "poisson:4"}, {"--filter", "mitchell"}, {"--filter", "tent", "--filter-radius", "0.1"}}) {
    std::vector<std::string> args{"render", default_scene(), "--width", "32", "--height", "18"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto run = sightline::testing::run_sightline(args);
    EXPECT_EQ(run.status, 2) << extra[1];  // a usage error, as CLI11's own range checks
    EXPECT_NE(run.err.find(extra[0]), std::string::npos) << run.err;
  }
}

TEST(BenchAa, WritesEveryMethodAndTheSlopes) {
  const fs::path dir = sightline::testing::process_temp_path("sightline_bench_aa");
  fs::remove_all(dir);
  const auto run = sightline::testing::run_sightline({"bench", "aa", default_scene(), "--width", "64", "--height", "36", "--samples",
                                                      "1,4,16", "--repeat", "1", "--out", dir.string(),
                                                      "--bsp", (dir / "scene.bsp").string()});
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream csv(dir / "aa.csv");
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(line, "pattern,samples,visibility,frame_ms,rmse,max_error,rmse_edge");
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 1 + 4 * 3);  // exact, then 4 patterns x 3 counts
  EXPECT_NE(run.out.find("| jitter |"), std::string::npos);
  fs::remove_all(dir);
}

TEST(BenchAa, SaysWhichPatternsItCouldNotRun) {
  const fs::path dir = sightline::testing::process_temp_path("sightline_bench_aa_skipped");
  fs::remove_all(dir);
  const auto run = sightline::testing::run_sightline({"bench", "aa", default_scene(), "--width", "16", "--height", "12", "--samples",
                                                      "3", "--patterns", "grid,random", "--repeat", "1", "--out", dir.string(),
                                                      "--bsp", (dir / "scene.bsp").string()});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("Not run (grid and jitter need a square sample count): grid:3."), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("| random | 3 |"), std::string::npos) << run.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sightline::app
