// The command with the camera files real pipelines write: render picks one camera by name, check
// takes every camera of the file, and a bad file stops it naming the file and the image.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "tests/support/run_cli.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::app {
namespace {

namespace fs = std::filesystem;
using sightline::testing::CliResult;

CliResult run(std::vector<std::string> args) { return sightline::testing::run_sightline(std::move(args)); }

const std::string kScene = (sightline::testing::data_dir() / "default" / "scene.json").string();
const fs::path kCameras = sightline::testing::source_dir() / "tests" / "mesh" / "fixtures" / "cameras";

class CameraFilesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sightline_camera_files_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(CameraFilesCli, RenderPicksOneCameraOfAColmapModelByImageName) {
  const CliResult r = run({"render", kScene, "--camera", (kCameras / "colmap").string(), "--camera-name", "front.jpg",
                           "--out", path("front.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("front.png")));
  EXPECT_NE(r.out.find("640x480"), std::string::npos) << r.out;  // the COLMAP camera's own size
}

TEST_F(CameraFilesCli, AModelOfOneImageNamesTheViewAfterTheImage) {
  // --frames finds a frame by its camera's name: a model of one image names it after the image,
  // not after the model's folder (whose stem is empty).
  const fs::path model = dir_ / "one_image";
  fs::create_directories(model);
  fs::copy_file(kCameras / "colmap" / "cameras.txt", model / "cameras.txt");
  {
    std::ofstream images(model / "images.txt");
    images << "1 1 0 0 0 0 0 5 1 front.jpg\n\n";
  }
  const CliResult rendered = run({"render", kScene, "--camera", model.string() + "/", "--aov", path("front.exr")});
  ASSERT_EQ(rendered.status, 0) << rendered.err;
  EXPECT_NE(rendered.out.find("from camera 'front.jpg'"), std::string::npos) << rendered.out;
  fs::create_directories(dir_ / "frames");
  fs::rename(path("front.exr"), dir_ / "frames" / "front.exr");
  const CliResult checked = run({"check", kScene, "--camera", model.string() + "/", "--frames", path("frames")});
  EXPECT_EQ(checked.status, 0) << checked.err;
  EXPECT_NE(checked.out.find("front.exr"), std::string::npos) << checked.out;
}

TEST_F(CameraFilesCli, AFileOfManyCamerasNeedsANameAndAnAbsentNameIsListed) {
  const CliResult many = run({"render", kScene, "--camera", (kCameras / "colmap").string(), "--out", path("a.png")});
  EXPECT_EQ(many.status, 1);
  EXPECT_NE(many.err.find("holds 3 cameras: choose one with --camera-name"), std::string::npos) << many.err;
  const CliResult absent = run({"render", kScene, "--camera", (kCameras / "colmap").string(), "--camera-name", "nope.jpg",
                                "--out", path("a.png")});
  EXPECT_EQ(absent.status, 1);
  EXPECT_NE(absent.err.find("no camera named 'nope.jpg' (the file holds 3 cameras: front.jpg, side.jpg, top.png)"),
            std::string::npos)
      << absent.err;
  EXPECT_FALSE(fs::exists(path("a.png")));
}

TEST_F(CameraFilesCli, CheckTakesEveryCameraOfTheFileAndFindsNoErrors) {
  for (const char* file : {"colmap", "transforms.json", "open3d_trajectory.json"}) {
    const CliResult r = run({"check", kScene, "--camera", (kCameras / file).string(), "--methods",
                             "zbuffer,bsp,depthsort,scanline,warnock", "--report", path("report.json")});
    ASSERT_EQ(r.status, 0) << file << ": " << r.err;
    EXPECT_NE(r.out.find(": 0 error pixels in"), std::string::npos) << file << ": " << r.out;
  }
}

TEST_F(CameraFilesCli, ABrokenCameraFileStopsTheCommandNamingTheFileAndTheImage) {
  const CliResult r = run({"render", kScene, "--camera", (kCameras / "bad" / "colmap_distorted").string(), "--out", path("a.png")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("images.txt: image 'a.jpg'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("lens distortion"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("a.png")));
  const CliResult frame = run({"check", kScene, "--camera", (kCameras / "bad" / "transforms_no_matrix.json").string()});
  EXPECT_EQ(frame.status, 1);
  EXPECT_NE(frame.err.find("transforms_no_matrix.json"), std::string::npos) << frame.err;
  EXPECT_NE(frame.err.find("transform_matrix"), std::string::npos) << frame.err;
}

}  // namespace
}  // namespace sightline::app
