// `sightline bsp build|info`, `render --method bsp` with its cache next to the scene, and
// `check --methods zbuffer,bsp`, run in-process through run_cli on a copy of the default scene.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/bsp_cache.hpp"
#include "app/cli.hpp"
#include "mesh/scene_builder.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::app {
namespace {

namespace fs = std::filesystem;

using sightline::testing::CliResult;

CliResult run(std::vector<std::string> args) { return sightline::testing::run_sightline(std::move(args)); }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

class BspCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sightline_bsp_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy(testing::data_dir() / "default", dir_ / "default");
    scene_ = (dir_ / "default" / "scene.json").string();
    cache_ = (dir_ / "default" / "scene.bsp").string();
    fs::remove(cache_);  // a cache a local run left in data/
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  nlohmann::json render_stats() {
    const CliResult r = run({"render", scene_, "--method", "bsp", "--stats", path("s.json"), "--width", "160", "--height", "90"});
    EXPECT_EQ(r.status, 0) << r.err;
    last_err_ = r.err;
    return nlohmann::json::parse(std::ifstream(path("s.json")));
  }

  fs::path dir_;
  std::string scene_, cache_, last_err_;
};

TEST_F(BspCommand, BuildWritesAFileThatInfoReads) {
  CliResult r = run({"bsp", "build", scene_, "-o", path("t.bsp"), "--candidates", "3", "--seed", "7", "--stats", path("b.json")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "fragments (ratio"));
  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(path("b.json")));
  EXPECT_EQ(stats.at("candidates").get<int>(), 3);
  EXPECT_EQ(stats.at("seed").get<int>(), 7);
  EXPECT_GE(stats.at("fragments").get<int>(), 5498);
  EXPECT_GT(stats.at("predicates").at("calls").get<int>(), 0);
  r = run({"bsp", "info", path("t.bsp"), "--scene", scene_});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "format version 1"));
  EXPECT_TRUE(contains(r.out, "3 candidates per node, seed 7"));
  EXPECT_TRUE(contains(r.out, "up to date"));
  // Without -o the file goes next to the scene.
  ASSERT_EQ(run({"bsp", "build", scene_}).status, 0);
  EXPECT_TRUE(fs::exists(cache_));
}

TEST_F(BspCommand, RenderBuildsTheCacheOnceThenUsesIt) {
  nlohmann::json stats = render_stats();
  EXPECT_EQ(stats.at("tree").at("source"), "built");
  EXPECT_TRUE(contains(last_err_, "building the BSP tree"));
  EXPECT_TRUE(fs::exists(cache_));
  stats = render_stats();
  EXPECT_EQ(stats.at("tree").at("source"), "file");
  EXPECT_FALSE(contains(last_err_, "building"));
  EXPECT_GT(stats.at("pixels").at("written").get<int>(), 0);
  EXPECT_GT(stats.at("traversal").at("nodes_visited").get<int>(), 0);
}

TEST_F(BspCommand, StaleOrCorruptCachesAreRebuiltAndSaidSo) {
  render_stats();
  // Move one mesh: the cache no longer matches the scene.
  std::string json;
  {
    std::ifstream in(scene_);
    json.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t at = json.find("[0, -0.2, 0]");
  ASSERT_NE(at, std::string::npos);
  json.replace(at, 12, "[0, -0.25, 0]");
  std::ofstream(scene_) << json;
  nlohmann::json stats = render_stats();
  EXPECT_EQ(stats.at("tree").at("source"), "built");
  EXPECT_TRUE(contains(last_err_, "stale")) << last_err_;
  // Corrupt it: rebuilt again, and `bsp info` reports the problem as an error.
  {
    std::fstream f(cache_, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(500);
    f.put('\x55');
  }
  const CliResult info = run({"bsp", "info", cache_});
  EXPECT_EQ(info.status, 1);
  EXPECT_TRUE(contains(info.err, "sightline: error: " + cache_ + ": corrupted")) << info.err;
  stats = render_stats();
  EXPECT_EQ(stats.at("tree").at("source"), "built");
  EXPECT_TRUE(contains(last_err_, "corrupted")) << last_err_;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A file named with --bsp is an input: damaged or of another scene, it is refused by name and
// left exactly as it was (only the implicit cache beside the scene is ever rebuilt).
TEST_F(BspCommand, ANamedBspFileThatIsBadIsRefusedAndNeverOverwritten) {
  ASSERT_EQ(run({"bsp", "build", scene_, "-o", path("good.bsp")}).status, 0);
  const std::string good = file_bytes(path("good.bsp"));
  // Truncated, corrupted, and built from another scene (a lone box).
  std::ofstream(path("truncated.bsp"), std::ios::binary) << good.substr(0, good.size() / 2);
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x40);
  std::ofstream(path("corrupted.bsp"), std::ios::binary) << flipped;
  std::ofstream(path("box.obj")) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 1 5 8 4\nf 2 3 7 6\n";
  ASSERT_EQ(run({"bsp", "build", path("box.obj"), "-o", path("other.bsp")}).status, 0);
  for (const auto& [file, reason] : std::vector<std::pair<std::string, std::string>>{
           {"truncated.bsp", "truncated"}, {"corrupted.bsp", "corrupted"}, {"other.bsp", "stale"}}) {
    const std::string before = file_bytes(path(file.c_str()));
    const CliResult r = run({"render", scene_, "--method", "bsp", "--bsp", path(file.c_str()), "--width", "80", "--height", "60"});
    EXPECT_EQ(r.status, 1) << file;
    EXPECT_TRUE(contains(r.err, "sightline: error: " + path(file.c_str()) + ": " + reason)) << r.err;
    EXPECT_EQ(file_bytes(path(file.c_str())), before) << file << " was rewritten";
  }
  // The good one is used as it is.
  const CliResult r = run({"render", scene_, "--method", "bsp", "--bsp", path("good.bsp"), "--width", "80", "--height", "60"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(file_bytes(path("good.bsp")), good);
}

TEST_F(BspCommand, ExplicitBspFileIsUsedAndWritten) {
  const CliResult r = run({"render", scene_, "--method", "bsp", "--bsp", path("mine.bsp"), "--width", "80", "--height", "60"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("mine.bsp")));
  EXPECT_FALSE(fs::exists(cache_));
}

TEST_F(BspCommand, CheckComparesBspWithTheRayCasterAndItsColours) {
  const CliResult r = run({"check", scene_, "--methods", "zbuffer,bsp", "--views", "2", "--width", "240", "--height", "160",
                           "--report", path("r.json")});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "0 error pixels in 2 views"));
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(path("r.json")));
  EXPECT_EQ(report.at("totals").at("bsp").at("error").get<int>(), 0);
  EXPECT_EQ(report.at("totals").at("bsp").at("color").at("unexplained").get<int>(), 0);
  EXPECT_FALSE(report.at("totals").at("zbuffer").contains("color"));
}

TEST_F(BspCommand, UsageErrors) {
  EXPECT_EQ(run({"bsp"}).status, 2);
  EXPECT_EQ(run({"bsp", "build"}).status, 2);
  EXPECT_EQ(run({"bsp", "build", scene_, "--candidates", "0"}).status, 2);
  const CliResult missing = run({"bsp", "info", path("none.bsp")});
  EXPECT_EQ(missing.status, 1);
  EXPECT_TRUE(contains(missing.err, "none.bsp"));
}

// Stress cases and benchmarks make scenes in memory: their trees must not land as files in the
// working directory under a made-up scene name.
TEST_F(BspCommand, ASceneMadeInMemoryGetsItsTreeWithoutAFile) {
  Scene scene;
  scene.source = dir_ / "made_in_memory" / "boxes";
  append_box(scene, {0, 0, 0}, {1, 1, 1}, "a", {1, 1, 1});
  append_box(scene, {0.5, 0.5, 0.5}, {2, 2, 2}, "b", {1, 1, 1});
  BspCache cache;
  EXPECT_GT(cache.tree_for(scene).info().fragments, 24u);
  EXPECT_TRUE(cache.report().at("file").is_null());
  EXPECT_EQ(cache.report().at("source"), "built");
  EXPECT_FALSE(fs::exists(dir_ / "made_in_memory"));
}

}  // namespace
}  // namespace sightline::app
