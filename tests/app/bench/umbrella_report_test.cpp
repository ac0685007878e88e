// `sightline bench` (the umbrella report) end to end in quick mode, and the measurements its
// sections rest on: what they must find is derived from the formats' and snapping's step sizes.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "app/bench/bsp_knobs_bench.hpp"
#include "app/bench/depth_format_bench.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::bench {
namespace {

namespace fs = std::filesystem;

std::string default_scene() { return (sightline::testing::data_dir() / "default" / "scene.json").string(); }

// Rows of a CSV file as maps from column name to text.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(BenchUmbrella, QuickRunWritesOneReportWithEverySectionNamingTheMachine) {
  const fs::path dir = sightline::testing::process_temp_path("sightline_bench_umbrella");
  fs::remove_all(dir);
  const auto run = sightline::testing::run_sightline(
      {"bench", "--quick", "--repeat", "1", "--scene", default_scene(), "--out", dir.string()});
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream in(dir / "report.md");
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* heading : {"Machine: ", "logical cores", "## Anti-aliasing", "## Sub-pixel bits", "## Depth formats",
                              "## BSP split candidates", "## BSP builder: exact predicates against plain double"})
    EXPECT_NE(report.find(heading), std::string::npos) << heading;

  // Every section's rows, measured in this run.
  EXPECT_EQ(read_csv(dir / "aa.csv").size(), 1u + 4u * 3u);
  const auto subpixel = read_csv(dir / "subpixel.csv");
  ASSERT_EQ(subpixel.size(), 3u);  // 2, 8, 16 bits
  const auto disagreeing = [](const std::map<std::string, std::string>& r) {
    return std::stoull(r.at("edge_px")) + std::stoull(r.at("depth_tie_px")) + std::stoull(r.at("error_px"));
  };
  EXPECT_GT(disagreeing(subpixel[0]), disagreeing(subpixel[2]));  // 2 bits snap by up to 1/8 px
  for (const auto& r : subpixel) EXPECT_EQ(r.at("error_px"), "0") << r.at("subpixel_bits");

  const auto depth = read_csv(dir / "depth_formats.csv");
  EXPECT_EQ(depth.size(), 2u * 5u);  // two gaps, five formats
  for (const auto& r : depth) {
    if (r.at("format") == "inverse-w" || r.at("format") == "float32-reversed") {
      EXPECT_EQ(r.at("error_px"), "0") << r.at("scene");
    }
    if (r.at("format") == "fixed16") {
      EXPECT_NE(r.at("error_px"), "0") << r.at("scene");
    }
  }
  EXPECT_EQ(read_csv(dir / "bsp_candidates.csv").size(), 2u);
  const auto arithmetic = read_csv(dir / "bsp_arithmetic.csv");
  ASSERT_EQ(arithmetic.size(), 2u);
  EXPECT_EQ(arithmetic[0].at("arithmetic"), "exact");
  EXPECT_EQ(arithmetic[0].at("wrong_side"), "0");
  EXPECT_EQ(arithmetic[0].at("painter_error_px"), "0");
  fs::remove_all(dir);
}

TEST(BenchUmbrella, UnknownSubcommandsAreUsageErrors) {
  const auto run = sightline::testing::run_sightline({"bench", "nonsense"});
  EXPECT_EQ(run.status, 2) << run.err;
}

TEST(BenchUmbrella, ABadSceneIsRefusedNamingTheFileBeforeAnySectionRuns) {
  const fs::path dir = sightline::testing::process_temp_path("sightline_bench_umbrella_bad");
  const std::string bad = (sightline::testing::data_dir() / "bad" / "nan_vertex.obj").string();
  const auto run = sightline::testing::run_sightline({"bench", "--quick", "--scene", default_scene(), "--bsp-scene", bad, "--out", dir.string()});
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("nan_vertex.obj"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("anti-aliasing"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "report.md"));
  fs::remove_all(dir);
}

TEST(DepthFormatBench, LadderFindsWhereEachFormatStopsSeparatingThePairs) {
  DepthFormatBenchOptions o;
  o.width = 120, o.height = 90, o.repeat = 1, o.gaps = {1e-5}, o.stress_scenes = false;
  const std::vector<DepthFormatPoint> points = run_depth_format_bench(o);
  ASSERT_EQ(points.size(), raster::depth_formats().size());
  for (const DepthFormatPoint& p : points) {
    ASSERT_EQ(p.errors_by_row.size(), ladder_depths().size());
    EXPECT_GT(p.covered, 0u);
    switch (p.format) {
      case DepthFormat::InverseW:
      case DepthFormat::Float32Reversed: EXPECT_EQ(p.error, 0u) << raster::depth_format_name(p.format); break;
      case DepthFormat::Fixed16:
        // One step spans 1.5e-4 w^2 / w = 1.5e-4 relative at w = 1: above the gap from the first row on.
        EXPECT_GT(p.errors_by_row[0], 0u);
        break;
      default:
        // fixed24 and float32: 6e-7 relative at w = 1 and 2.4e-6 at w = 4 (separated); 1.5e-3 at
        // w = 256 (merged).
        EXPECT_EQ(p.errors_by_row[0] + p.errors_by_row[1], 0u) << raster::depth_format_name(p.format);
        EXPECT_GT(p.errors_by_row[4], 0u) << raster::depth_format_name(p.format);
    }
  }
}

TEST(DepthFormatBench, LadderPairsAreOrderedBackFirstAndFaceTheCamera) {
  const Ladder l = make_coplanar_ladder(1e-3, 96, 72);
  ASSERT_EQ(l.rows.size(), ladder_depths().size());
  for (std::size_t r = 0; r < l.rows.size(); ++r) {
    const Scene& row = l.rows[r];
    ASSERT_EQ(row.triangles.size(), 3u * 4u);  // tilts x two quads of two triangles
    for (std::size_t pair = 0; pair < 3; ++pair) {
      // The back quad (first) is farther along the view axis than the front one at its centre.
      const auto centre_z = [&](std::size_t first_triangle) {
        const Triangle& t = row.triangles[first_triangle];
        return 0.5 * (row.vertices[t[0]].z + row.vertices[t[2]].z);  // corners 0 and 2: a diagonal
      };
      const double back = centre_z(4 * pair), front = centre_z(4 * pair + 2);
      EXPECT_NEAR(back, -ladder_depths()[r], 1e-9 * ladder_depths()[r]);
      EXPECT_GT(front, back);
      EXPECT_NEAR(front - back, 1e-3 * ladder_depths()[r] * std::cos(std::array{0.0, 40.0, 70.0}[pair] * M_PI / 180.0),
                  1e-9 * ladder_depths()[r]);
    }
  }
  EXPECT_EQ(l.camera.near, 0.1);
  EXPECT_EQ(l.camera.far, 1000.0);
}

TEST(BspKnobsBench, ExactTreesAuditCleanAndEightCandidatesMakeFewerFragmentsThanOne) {
  BspKnobsOptions o;
  o.scene = default_scene();
  o.candidates = {1, 8};
  o.views = 2, o.repeat = 1, o.stress_scenes = false;
  const BspKnobsResult r = run_bsp_knobs_bench(o);
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_LT(r.candidates[1].fragments, r.candidates[0].fragments);  // scoring 8 planes beats taking the first
  ASSERT_EQ(r.arithmetic.size(), 2u);
  EXPECT_EQ(r.arithmetic[0].arithmetic, "exact");
  EXPECT_EQ(r.arithmetic[0].wrong_side, 0u);
  EXPECT_EQ(r.arithmetic[0].off_plane, 0u);
  EXPECT_EQ(r.arithmetic[0].unconstructible, 0u);
  EXPECT_GT(r.arithmetic[0].side_tests, 0u);
}

}  // namespace
}  // namespace sightline::bench
