// End-to-end tests of the sightline command, run in-process through run_cli.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/cli.hpp"
#include <sightline/scene.hpp>
#include "raster/image_io.hpp"
#include "raster/render_zbuffer.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::app {
namespace {

namespace fs = std::filesystem;
using sightline::testing::data_dir;

using sightline::testing::CliResult;

CliResult run(std::vector<std::string> args) { return sightline::testing::run_sightline(std::move(args)); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / (std::string("sightline_cli_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

const std::string kDefaultScene = (data_dir() / "default" / "scene.json").string();

TEST_F(Cli, RenderWritesImageAovAndStats) {
  const CliResult r = run({"render", kDefaultScene, "--out", path("f.png"), "--aov", path("f.exr"), "--stats",
                           path("s.json"), "--repeat", "3"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("f.png")));
  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(path("s.json")));
  EXPECT_GT(stats.at("frame_ms").get<double>(), 0.0);
  EXPECT_EQ(stats.at("frame_ms_runs").size(), 3u);
  EXPECT_GE(stats.at("prepare_ms").get<double>(), 0.0);
  EXPECT_GT(stats.at("triangles").at("in").get<int>(), 0);
  EXPECT_GT(stats.at("pixels").at("covered").get<int>(), 0);
  EXPECT_TRUE(stats.at("color").get<bool>());  // the PNG and the AOV's R,G,B show it
  // The AOV holds exactly what the renderer produced.
  const Scene scene = load_scene(kDefaultScene);
  const Frame aov = raster::read_aov_exr(path("f.exr"));
  EXPECT_EQ(aov.width, 960);
  EXPECT_EQ(aov.height, 540);
  EXPECT_EQ(stats.at("pixels").at("covered").get<std::size_t>(), covered_pixels(aov));
}

TEST_F(Cli, AnAovOfZAndIdAloneHoldsTheSameFrameAndNoColourIsShaded) {
  const CliResult all = run({"render", kDefaultScene, "--width", "160", "--height", "90", "--aov", path("all.exr")});
  ASSERT_EQ(all.status, 0) << all.err;
  const CliResult ids = run({"render", kDefaultScene, "--width", "160", "--height", "90", "--aov", path("ids.exr"),
                             "--aov-channels", "Z,id", "--stats", path("s.json")});
  ASSERT_EQ(ids.status, 0) << ids.err;
  raster::AovChannels present;
  const Frame z_id = raster::read_aov_exr(path("ids.exr"), &present);
  EXPECT_FALSE(present.color);
  EXPECT_TRUE(present.depth && present.id);
  EXPECT_TRUE(z_id.color.empty());
  const Frame full = raster::read_aov_exr(path("all.exr"));
  EXPECT_EQ(z_id.id, full.id);
  EXPECT_EQ(z_id.depth, full.depth);
  // Nothing shown needed colour: the resolve did not run.
  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(path("s.json")));
  EXPECT_FALSE(stats.at("color").get<bool>()) << stats.dump();
  const CliResult depth_only = run({"render", kDefaultScene, "--width", "16", "--height", "9", "--aov", path("z.exr"),
                                    "--aov-channels", "Z"});
  ASSERT_EQ(depth_only.status, 0) << depth_only.err;
  raster::read_aov_exr(path("z.exr"), &present);
  EXPECT_TRUE(present.depth && !present.id && !present.color);
  EXPECT_EQ(run({"render", kDefaultScene, "--aov", path("x.exr"), "--aov-channels", "R,Z"}).status, 2);
  EXPECT_EQ(run({"render", kDefaultScene, "--aov", path("x.exr"), "--aov-channels", "depth"}).status, 2);
}

TEST_F(Cli, InfoPrintsTheMeshReport) {
  const CliResult r = run({"info", kDefaultScene});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("mesh 'torus'"), std::string::npos);
  EXPECT_NE(r.out.find("closed"), std::string::npos);
  EXPECT_NE(r.out.find("open"), std::string::npos);  // the terrain
}

TEST_F(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run({}).status, 2);
  EXPECT_EQ(run({"render"}).status, 2);
  EXPECT_EQ(run({"render", kDefaultScene, "--no-such-flag"}).status, 2);
  EXPECT_EQ(run({"render", kDefaultScene, "--cull", "sometimes"}).status, 2);
  EXPECT_EQ(run({"render", kDefaultScene, "--subpixel-bits", "0"}).status, 2);
  EXPECT_EQ(run({"render", kDefaultScene, "--method", "magic"}).status, 2);
  EXPECT_EQ(run({"render", kDefaultScene, "--width", "100"}).status, 2);
  EXPECT_EQ(run({"render", kDefaultScene, "--raster", "quick"}).status, 2);
  EXPECT_EQ(run({"check", kDefaultScene, "--raster", "quick"}).status, 2);
}

TEST_F(Cli, HelpExitsWithZero) {
  EXPECT_EQ(run({"--help"}).status, 0);
  EXPECT_EQ(run({"render", "--help"}).status, 0);
  EXPECT_EQ(run({"info", "--help"}).status, 0);
}

TEST_F(Cli, MissingSceneIsAnErrorNamingTheFile) {
  const CliResult r = run({"render", path("nope.json"), "--out", path("f.png")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("sightline: error: "), std::string::npos);
  EXPECT_NE(r.err.find("nope.json"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("f.png")));
}

TEST_F(Cli, OutputsThatCannotBeWrittenAreNamedAsGiven) {
  // A folder given as the image, and an extension no writer takes: the error names the path asked
  // for (not the temporary file beside it) and what is wrong.
  fs::create_directories(path("folder.png"));
  const CliResult folder = run({"render", kDefaultScene, "--width", "32", "--height", "24", "--out", path("folder.png")});
  EXPECT_EQ(folder.status, 1);
  EXPECT_NE(folder.err.find(path("folder.png") + ": is a directory"), std::string::npos) << folder.err;
  const CliResult unknown = run({"render", kDefaultScene, "--width", "32", "--height", "24", "--out", path("f.xyz")});
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.err.find(path("f.xyz") + ": no image writer for the extension '.xyz'"), std::string::npos) << unknown.err;
  EXPECT_EQ(unknown.err.find(".tmp"), std::string::npos) << unknown.err;
  // --frames takes a folder.
  std::ofstream(path("frame.npy")) << "x";
  const CliResult frames = run({"check", kDefaultScene, "--width", "32", "--height", "24", "--frames", path("frame.npy")});
  EXPECT_EQ(frames.status, 1);
  EXPECT_NE(frames.err.find(path("frame.npy") + ": is not a folder"), std::string::npos) << frames.err;
}

TEST_F(Cli, CheckRefusesFlagsThatWouldChangeNothing) {
  const auto refused = [&](const std::vector<std::string>& flags, const std::string& needle) {
    std::vector<std::string> args{"check", kDefaultScene, "--width", "32", "--height", "24"};
    args.insert(args.end(), flags.begin(), flags.end());
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  };
  refused({"--depth-kind", "window"}, "--depth-kind describes a frame made elsewhere: it goes with --frame or --frames");
  refused({"--id-offset", "1"}, "--id-offset describes a frame made elsewhere");
  refused({"--frame", path("f.npy"), "--methods", "bsp"}, "--methods is for checking Sightline's own methods");
  refused({"--frame", path("f.npy"), "--near", "0.1", "--far", "10"}, "--near goes with --depth-kind window or reversed (z depth");
  refused({"--frame", path("f.npy"), "--depth-kind", "distance", "--far", "10"}, "--far goes with --depth-kind window or reversed");
}

TEST_F(Cli, EveryBadFixtureFailsCleanlyAndWritesNothing) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(data_dir() / "bad")) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md") continue;
    const bool camera_file = name.rfind("camera_", 0) == 0;
    const std::vector<std::string> args =
        camera_file ? std::vector<std::string>{"render", kDefaultScene, "--camera", entry.path().string(), "--out", path("f.png")}
                    : std::vector<std::string>{"render", entry.path().string(), "--out", path("f.png")};
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 1) << name << ": " << r.err;
    EXPECT_NE(r.err.find("sightline: error: "), std::string::npos) << name;
    EXPECT_NE(r.err.find(name), std::string::npos) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("f.png"))) << name;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST_F(Cli, BothRasterPathsWriteTheSameAovAndTheFastOneReportsWhatItSkipped) {
  for (const char* raster : {"fast", "reference"}) {
    const CliResult r = run({"render", kDefaultScene, "--raster", raster, "--aov", path((std::string(raster) + ".exr").c_str()),
                             "--stats", path((std::string(raster) + ".json").c_str())});
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const Frame fast = raster::read_aov_exr(path("fast.exr")), reference = raster::read_aov_exr(path("reference.exr"));
  EXPECT_EQ(fast.id, reference.id);
  EXPECT_EQ(fast.depth, reference.depth);
  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(path("fast.json")));
  EXPECT_EQ(stats.at("raster"), "fast");
  EXPECT_GT(stats.at("binning").at("tiles").get<int>(), 0);
  EXPECT_TRUE(stats.at("binning").contains("triangles_depth_rejected"));
  EXPECT_TRUE(stats.at("binning").contains("tiles_untouched"));
  EXPECT_TRUE(stats.at("triangles").contains("culled_backface"));
  EXPECT_TRUE(stats.at("triangles").contains("culled_frustum"));
  EXPECT_TRUE(stats.at("binning").contains("no_sample_triangles"));
  // The Renderer draws with the scene's clusters: every triangle is in one of them.
  EXPECT_GT(stats.at("clusters").at("clusters").get<int>(), 0);
  EXPECT_LE(stats.at("clusters").at("frustum_culled").get<int>() + stats.at("clusters").at("backface_culled").get<int>(),
            stats.at("clusters").at("clusters").get<int>());
  // The occlusion test's counters (the small default scene does not need it: no occluders).
  EXPECT_EQ(stats.at("clusters").at("occluders").get<int>(), 0);
  EXPECT_EQ(stats.at("clusters").at("occlusion_culled").get<int>(), 0);
  EXPECT_GE(stats.at("clusters").at("hidden_estimate").get<double>(), 0.0);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(path("reference.json"))).at("raster"), "reference");
}

TEST_F(Cli, CheckAcceptsEitherRasterPath) {
  for (const char* raster : {"fast", "reference"})
    EXPECT_EQ(run({"check", kDefaultScene, "--camera", "top", "--width", "160", "--height", "120", "--raster", raster}).status, 0)
        << raster;
}

TEST_F(Cli, AMethodNamedTwiceIsCheckedOnce) {
  const auto covered = [&](const char* methods) {
    const CliResult r = run({"check", kDefaultScene, "--width", "64", "--height", "48", "--methods", methods, "--report", path("r.json")});
    EXPECT_EQ(r.status, 0) << r.err;
    const nlohmann::json report = nlohmann::json::parse(std::ifstream(path("r.json")));
    EXPECT_EQ(report.at("totals").size(), 1u) << methods;
    return report.at("totals").at("zbuffer").at("covered_reference").get<std::uint64_t>();
  };
  EXPECT_EQ(covered("zbuffer,zbuffer"), covered("zbuffer"));
}

TEST_F(Cli, DepthFormatIsChosenByNameRunsOnTheReferenceAndUnknownNamesAreUsageErrors) {
  const CliResult r = run({"render", kDefaultScene, "--width", "160", "--height", "90", "--depth-format", "fixed16", "--stats",
                           path("s.json"), "--aov", path("f.exr")});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(path("s.json")));
  EXPECT_EQ(stats.at("depth_format"), "fixed16");
  EXPECT_EQ(stats.at("raster"), "reference");
  EXPECT_GT(covered_pixels(raster::read_aov_exr(path("f.exr"))), 0u);
  for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
           {"--depth-format", "fixed32"}, {"--depth-format", "fixed24", "--method", "raycast"}, {"--depth-format", "fixed24", "--aa", "grid:4"}}) {
    std::vector<std::string> args{"render", kDefaultScene, "--width", "32", "--height", "18"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult bad = run(args);
    EXPECT_EQ(bad.status, 2) << extra.back();
    EXPECT_NE(bad.err.find("--depth-format"), std::string::npos) << bad.err;
  }
  // The check takes it too. The default scene's surfaces are far apart for its clip planes: even
  // 16 bits separate them (the bench's coplanar ladder is where the formats part ways).
  const CliResult check = run({"check", kDefaultScene, "--camera", "main", "--width", "160", "--height", "90", "--methods",
                               "zbuffer", "--depth-format", "fixed16"});
  EXPECT_EQ(check.status, 0) << check.err << check.out;
}

TEST_F(Cli, SceneCameraCanBeChosenByName) {
  const CliResult r = run({"render", kDefaultScene, "--camera", "top", "--aov", path("top.exr")});
  ASSERT_EQ(r.status, 0) << r.err;
  const Frame f = raster::read_aov_exr(path("top.exr"));
  EXPECT_EQ(f.width, 640);
  EXPECT_EQ(f.height, 640);
}

TEST_F(Cli, BareMeshFileIsFramedAutomatically) {
  const CliResult r = run({"render", (data_dir() / "default" / "sphere.ply").string(), "--width", "64", "--height", "48",
                           "--aov", path("s.exr")});
  ASSERT_EQ(r.status, 0) << r.err;
  const Frame f = raster::read_aov_exr(path("s.exr"));
  EXPECT_GT(covered_pixels(f), 64u * 48u / 8);
  EXPECT_LT(covered_pixels(f), 64u * 48u);
  // Framing leaves a margin: the border rows are empty.
  for (int x = 0; x < 64; ++x) EXPECT_EQ(f.id[f.index(x, 0)], kNoHit);
}

}  // namespace
}  // namespace sightline::app

namespace sightline::app {
namespace {

// Difference images go inside --diff-dir, named from the camera's base name, however the camera
// file was named (absolute, or relative with folders).
TEST_F(Cli, DiffImagesAreNamedFromTheCameraAndWrittenInsideTheDiffDir) {
  fs::create_directories(dir_ / "cams" / "deep");
  std::ofstream(dir_ / "cams" / "deep" / "front.json")
      << R"({"eye": [0, 2, 9], "target": [0, 0, 0], "width": 64, "height": 48})";
  const fs::path camera = dir_ / "cams" / "deep" / "front.json";
  CliResult r = run({"check", kDefaultScene, "--camera", camera.string(), "--methods", "zbuffer,bsp", "--diff-dir", path("diff"),
                     "--bsp", path("tree.bsp")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "diff" / "front_zbuffer.png"));
  EXPECT_TRUE(fs::exists(dir_ / "diff" / "front_bsp.png"));
  std::size_t beside_camera = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "cams" / "deep")) beside_camera += entry.path() != camera;
  EXPECT_EQ(beside_camera, 0u) << "a diff image was written next to the camera file";
  // A relative path with folders, from another working directory.
  const fs::path old = fs::current_path();
  fs::current_path(dir_);
  r = run({"check", kDefaultScene, "--camera", "cams/deep/front.json", "--diff-dir", "diff2"});
  fs::current_path(old);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "diff2" / "front_zbuffer.png"));
  EXPECT_FALSE(fs::exists(dir_ / "diff2" / "cams"));
}

}  // namespace
}  // namespace sightline::app

namespace sightline::app {
namespace {

// The budget from --memory-limit (or SIGHTLINE_MEMORY_LIMIT_MB) holds on the default fast path and
// leaves no output behind; raised, the same command runs.
TEST_F(Cli, AMemoryLimitBelowTheFrameRefusesTheRenderAndWritesNothing) {
  const CliResult r = run({"render", kDefaultScene, "--width", "4000", "--height", "4000", "--memory-limit", "100", "--out",
                           path("f.png"), "--aov", path("f.exr")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("image: needs about 306 MiB for a 4000x4000 frame, more than the 100 MiB budget"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("f.png")));
  EXPECT_FALSE(fs::exists(path("f.exr")));
  ::setenv("SIGHTLINE_MEMORY_LIMIT_MB", "100", 1);
  const CliResult env = run({"check", kDefaultScene, "--width", "4000", "--height", "4000", "--report", path("r.json")});
  ::unsetenv("SIGHTLINE_MEMORY_LIMIT_MB");
  EXPECT_EQ(env.status, 1);
  EXPECT_NE(env.err.find("more than the 100 MiB budget"), std::string::npos) << env.err;
  EXPECT_FALSE(fs::exists(path("r.json")));
  const CliResult fits = run({"render", kDefaultScene, "--width", "400", "--height", "400", "--memory-limit", "100", "--out",
                              path("f.png")});
  EXPECT_EQ(fits.status, 0) << fits.err;
  EXPECT_TRUE(fs::exists(path("f.png")));
}

// The aliasing study's reference is said to be too large before it is rendered.
TEST_F(Cli, AliasingRefusesAReferenceBeyondTheBudgetOrTheImageSide) {
  ::setenv("SIGHTLINE_MEMORY_LIMIT_MB", "100", 1);
  const CliResult budget = run({"aliasing", "--size", "1024", "--scale", "8", "--out", path("a")});
  ::unsetenv("SIGHTLINE_MEMORY_LIMIT_MB");
  EXPECT_EQ(budget.status, 1);
  EXPECT_NE(budget.err.find("needs about 4096 MiB for the 8192x8192 reference"), std::string::npos) << budget.err;
  const CliResult side = run({"aliasing", "--size", "2048", "--scale", "16", "--out", path("a")});
  EXPECT_EQ(side.status, 2);
  EXPECT_NE(side.err.find("--size x --scale: the reference would be 32768x32768"), std::string::npos) << side.err;
}

// The environment's budget takes what --memory-limit takes, and says so otherwise.
TEST_F(Cli, AnEnvironmentBudgetOutsideTheFlagsRangeIsAnError) {
  for (const char* mib : {"0.5", "1e30", "nan", "12MB"}) {
    ::setenv("SIGHTLINE_MEMORY_LIMIT_MB", mib, 1);
    const CliResult r = run({"render", kDefaultScene, "--width", "64", "--height", "48"});
    ::unsetenv("SIGHTLINE_MEMORY_LIMIT_MB");
    EXPECT_EQ(r.status, 1) << mib;
    EXPECT_NE(r.err.find("is not a number of MiB from 1 to 1000000000"), std::string::npos) << mib << ": " << r.err;
  }
}

}  // namespace
}  // namespace sightline::app
