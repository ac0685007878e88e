// transforms.json (nerfstudio, instant-ngp): per-frame overrides, camera_angle_x, applied_transform
// undone, lens distortion as nerfstudio states it giving the COLMAP model's camera, and malformed
// frames (a folding distortion, coefficients OpenCV lacks) refused naming the file and the frame.
#include <sightline/camera_files.hpp>

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

#include <sightline/error.hpp>
#include "tests/mesh/camera_files/camera_files_test_util.hpp"

namespace sightline {
namespace {

using testing::camera_fixture;
using testing::ColmapTestCamera;
using testing::ColmapTestImage;
using testing::TempDir;

constexpr const char* kLookDownMinusZ = R"([[1,0,0,0],[0,1,0,0],[0,0,1,3],[0,0,0,1]])";

std::vector<NamedCamera> read_transforms(const TempDir& dir, const std::string& json) {
  return read_camera_file(dir.write("transforms.json", json));
}

TEST(NerfstudioTransforms, FrameValuesOverrideTheTopLevelOnes) {
  const std::vector<NamedCamera> cameras = read_camera_file(camera_fixture("transforms.json"));
  ASSERT_EQ(cameras.size(), 2u);
  EXPECT_EQ(cameras[0].name, "images/front.jpg");
  EXPECT_EQ(cameras[1].name, "images/top.png");
  const Camera& front = cameras[0].spec.camera;
  EXPECT_EQ(front.width, 640);
  EXPECT_EQ(front.height, 480);
  EXPECT_EQ(*front.pinhole, (Pinhole{520.5, 515.25, 320.5, 240.75, PixelCenters::Half}));
  const Camera& top = cameras[1].spec.camera;
  EXPECT_EQ(top.width, 800);
  EXPECT_EQ(*top.pinhole, (Pinhole{700, 700, 400, 300, PixelCenters::Half}));
  for (const NamedCamera& c : cameras) {
    EXPECT_TRUE(c.spec.has_size);
    EXPECT_FALSE(c.spec.has_clip);
  }
}

TEST(NerfstudioTransforms, WithoutAppliedTransformThePoseIsTheWorldsOwn) {
  TempDir dir;
  // OpenGL camera at (1, 2, 3), axes unrotated: it looks down the world's -Z with +Y up.
  const auto cameras = read_transforms(dir, std::string(R"({"fl_x": 400, "fl_y": 400, "w": 640, "h": 480,
      "frames": [{"file_path": "a.png", "transform_matrix": [[1,0,0,1],[0,1,0,2],[0,0,1,3],[0,0,0,1]]}]})"));
  const Camera& c = cameras[0].spec.camera;
  EXPECT_NEAR(glm::length(c.eye - glm::dvec3(1, 2, 3)), 0.0, 1e-12);
  const glm::dvec3 forward = glm::normalize(c.target - c.eye);
  EXPECT_NEAR(glm::length(forward - glm::dvec3(0, 0, -1)), 0.0, 1e-12);
  EXPECT_GT(glm::normalize(c.up).y, 1.0 - 1e-12);
  // cx, cy default to the image centre (instant-ngp's principal point 0.5).
  EXPECT_EQ(*c.pinhole, (Pinhole{400, 400, 320, 240, PixelCenters::Half}));
  // A point straight ahead lands on the principal point.
  const std::vector<glm::dvec3> ahead{{1, 2, -7}};
  const auto uv = project_points(c, ahead);
  EXPECT_NEAR(uv[0].x, 320.0, 1e-9);
  EXPECT_NEAR(uv[0].y, 240.0, 1e-9);
}

TEST(NerfstudioTransforms, AppliedTransformIsUndone) {
  TempDir dir;
  // Saved = A original with A = nerfstudio's [[1,0,0],[0,0,1],[0,-1,0]]: a camera saved at (1, 2, 3)
  // was at A^-1 (1, 2, 3) = (1, -3, 2) in the original world.
  const std::string frames =
      R"("frames": [{"file_path": "a.png", "transform_matrix": [[1,0,0,1],[0,1,0,2],[0,0,1,3],[0,0,0,1]]}])";
  for (const char* applied : {R"([[1,0,0,0],[0,0,1,0],[0,-1,0,0]])", R"([[1,0,0,0],[0,0,1,0],[0,-1,0,0],[0,0,0,1]])"}) {
    const auto cameras = read_transforms(
        dir, std::string(R"({"fl_x": 400, "w": 640, "h": 480, "applied_transform": )") + applied + ", " + frames + "}");
    EXPECT_NEAR(glm::length(cameras[0].spec.camera.eye - glm::dvec3(1, -3, 2)), 0.0, 1e-12) << applied;
  }
}

TEST(NerfstudioTransforms, CameraAngleXGivesTheFocalLengthAsInstantNgpDoes) {
  TempDir dir;
  const double angle = 0.6911112070083618;  // the NeRF synthetic scenes' camera_angle_x
  const auto cameras = read_transforms(dir, "{\"camera_angle_x\": 0.6911112070083618, \"w\": 800, \"h\": 800, "
                                            "\"frames\": [{\"file_path\": \"./train/r_0\", \"transform_matrix\": " +
                                                std::string(kLookDownMinusZ) + "}]}");
  const double f = 0.5 * 800 / std::tan(0.5 * angle);
  const Pinhole& k = *cameras[0].spec.camera.pinhole;
  EXPECT_NEAR(k.fx, f, 1e-9);
  EXPECT_NEAR(k.fy, f, 1e-9);
  EXPECT_EQ(k.cx, 400.0);
  EXPECT_EQ(k.cy, 400.0);
}

TEST(NerfstudioTransforms, AFrameWithoutTransformMatrixIsRefusedNamingIt) {
  const auto path = camera_fixture("bad/transforms_no_matrix.json");
  SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat,
                       path.string() + ": frame 'images/0002.png': frames[1]: missing required key 'transform_matrix'");
}

// The transforms.json colmap_to_json makes of a COLMAP model gives the model's cameras, distortion
// and all (the poses here are exact in binary, so the cameras are equal, not only close).
TEST(NerfstudioTransforms, DistortionKeysGiveTheColmapModelsCamera) {
  const std::vector<ColmapTestImage> images = {{1, {1, 0, 0, 0}, {0, 0, 5}, 1, "front.jpg"},
                                               {5, {0.5, 0.5, 0.5, 0.5}, {0.25, -0.5, 6}, 1, "top.png"}};
  const ColmapTestCamera cameras[] = {
      {1, 2, 640, 480, {500, 320.5, 240.5, 0.05}},                                   // SIMPLE_RADIAL
      {1, 3, 640, 480, {500, 320.5, 240.5, 0.05, -0.01}},                            // RADIAL
      {1, 4, 640, 480, {500, 510, 320.5, 240.5, 0.05, -0.01, 0.001, -0.002}},        // OPENCV
      {1, 5, 640, 480, {400, 410, 320.5, 240.5, 0.05, -0.01, 0.002, -0.001}},        // OPENCV_FISHEYE
  };
  for (const ColmapTestCamera& camera : cameras) {
    SCOPED_TRACE(camera.model_id);
    TempDir dir;
    dir.write("m/cameras.bin", testing::colmap_cameras_bin({camera}));
    dir.write("m/images.bin", testing::colmap_images_bin(images));
    const auto colmap = read_camera_file(dir.path() / "m");
    const auto nerfstudio = read_transforms(dir, testing::nerfstudio_transforms_json({camera}, images));
    ASSERT_EQ(nerfstudio.size(), colmap.size());
    for (std::size_t i = 0; i < colmap.size(); ++i) {
      ASSERT_TRUE(colmap[i].spec.camera.distortion.has_value());
      EXPECT_TRUE(nerfstudio[i].spec.camera == colmap[i].spec.camera) << colmap[i].name;
    }
  }
}

// The hand-written transforms fixtures describe the cameras of the COLMAP fixture colmap_lens.
TEST(NerfstudioTransforms, OpencvAndFisheyeFixturesEqualTheColmapLensFixture) {
  const auto colmap = read_camera_file(camera_fixture("colmap_lens"));
  ASSERT_EQ(colmap.size(), 2u);
  const auto opencv = read_camera_file(camera_fixture("transforms_opencv.json"));
  const auto fisheye = read_camera_file(camera_fixture("transforms_fisheye.json"));
  EXPECT_TRUE(opencv.at(0).spec.camera == colmap[0].spec.camera);
  EXPECT_TRUE(fisheye.at(0).spec.camera == colmap[1].spec.camera);
  EXPECT_TRUE(*opencv[0].spec.camera.distortion ==
              (Distortion{.model = Distortion::Model::OpenCv, .k1 = 0.1, .k2 = -0.02, .p1 = 0.001, .p2 = -0.002}));
  EXPECT_TRUE(*fisheye[0].spec.camera.distortion ==
              (Distortion{.model = Distortion::Model::Fisheye, .k1 = 0.05, .k2 = -0.01, .k3 = 0.002, .k4 = -0.001}));
}

// nerfstudio's k3 is OpenCV's (the r^6 term); distortion_params lists [k1, k2, k3, k4, p1, p2].
TEST(NerfstudioTransforms, K3AndDistortionParamsMapToOpenCvsCoefficients) {
  TempDir dir;
  const std::string frame =
      std::string(R"("frames": [{"file_path": "a.png", "transform_matrix": )") + kLookDownMinusZ + "}]";
  const Distortion expected{
      .model = Distortion::Model::OpenCv, .k1 = 0.05, .k2 = -0.01, .k3 = 0.003, .p1 = 0.001, .p2 = -0.002};
  for (const std::string& lens : {std::string(R"("k1": 0.05, "k2": -0.01, "k3": 0.003, "p1": 0.001, "p2": -0.002)"),
                                  std::string(R"("distortion_params": [0.05, -0.01, 0.003, 0, 0.001, -0.002])")}) {
    const auto cameras = read_transforms(dir, R"({"fl_x": 500, "w": 640, "h": 480, )" + lens + ", " + frame + "}");
    ASSERT_TRUE(cameras[0].spec.camera.distortion.has_value()) << lens;
    EXPECT_TRUE(*cameras[0].spec.camera.distortion == expected) << lens;
  }
  // All zero: a pinhole.
  const auto pinhole = read_transforms(
      dir, R"({"camera_model": "OPENCV", "fl_x": 500, "w": 640, "h": 480, "k1": 0, "k2": 0, "p1": 0, "p2": 0, )" + frame +
               "}");
  EXPECT_FALSE(pinhole[0].spec.camera.distortion.has_value());
}

// A frame that states a distortion has its own set, whole; the others take the top level's.
TEST(NerfstudioTransforms, AFramesDistortionReplacesTheTopLevelsWhole) {
  TempDir dir;
  const auto cameras = read_transforms(
      dir, std::string(R"({"fl_x": 500, "w": 640, "h": 480, "k1": 0.1, "k2": 0.01, "frames": [
           {"file_path": "own.png", "k1": 0.05, "transform_matrix": )") +
               kLookDownMinusZ + R"(}, {"file_path": "top.png", "transform_matrix": )" + kLookDownMinusZ + "}]}");
  EXPECT_TRUE(*cameras[0].spec.camera.distortion == (Distortion{.model = Distortion::Model::OpenCv, .k1 = 0.05}));
  EXPECT_TRUE(*cameras[1].spec.camera.distortion ==
              (Distortion{.model = Distortion::Model::OpenCv, .k1 = 0.1, .k2 = 0.01}));
}

TEST(NerfstudioTransforms, RefusesAFoldingDistortionNamingTheFileAndTheFrame) {
  const auto distorted = camera_fixture("bad/transforms_distorted.json");
  SL_EXPECT_ERROR_KIND(read_camera_file(distorted), ErrorKind::FileFormat,
                       distorted.string() +
                           ": frame 'images/0001.png': camera model OPENCV, k1 = -2, k2 = 0, k3 = 0, p1 = 0, p2 = 0: "
                           "lens distortion refused: the distortion folds the image");
  const auto wide = camera_fixture("bad/transforms_fisheye_wide.json");
  SL_EXPECT_ERROR_KIND(read_camera_file(wide), ErrorKind::FileFormat,
                       wide.string() + ": frame 'images/0001.png': camera model OPENCV_FISHEYE, k1 = 0, k2 = 0, k3 = 0, "
                                       "k4 = 0: lens distortion refused: the fisheye image reaches 90 degrees");
}

// nerfstudio's k4 is an r^8 term OpenCV's model lacks; its fisheye's p1, p2 have no counterpart.
TEST(NerfstudioTransforms, RefusesCoefficientsOpenCvLacksNamingTheKey) {
  TempDir dir;
  const std::string frame =
      std::string(R"("frames": [{"file_path": "p.png", "transform_matrix": )") + kLookDownMinusZ + "}]";
  const std::pair<std::string, std::string> cases[] = {
      {R"("camera_model": "OPENCV", "k1": 0.1, "k4": 0.01)", "frame 'p.png': k4: camera model OPENCV with k4 = 0.01:"},
      {R"("k4": 0.01)", "frame 'p.png': k4: no camera_model (a perspective camera) with k4 = 0.01:"},
      {R"("camera_model": "OPENCV", "distortion_params": [0, 0, 0, 0.01, 0, 0])",
       "frame 'p.png': distortion_params[3]: camera model OPENCV with k4 = 0.01:"},
      {R"("camera_model": "OPENCV_FISHEYE", "k1": 0.1, "p2": 0.001)",
       "frame 'p.png': p2: camera model OPENCV_FISHEYE with p2 = 0.001: OpenCV's fisheye model has no tangential terms"},
      {R"("distortion_params": [0, 0, 0, 0, 0])", "distortion_params: expected 6 numbers [k1, k2, k3, k4, p1, p2], got 5"},
      {R"("camera_model": "EQUIRECTANGULAR")", "frame 'p.png': camera_model: camera model EQUIRECTANGULAR is not supported"},
  };
  for (const auto& [keys, fragment] : cases) {
    const auto path = dir.write("t.json", R"({"fl_x": 500, "w": 640, "h": 480, )" + keys + ", " + frame + "}");
    SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, path.string() + ": ");
    SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, fragment);
  }
}

TEST(NerfstudioTransforms, RefusesNonPositiveFocalLengthsNamingTheFrame) {
  const auto path = camera_fixture("bad/transforms_negative_focal.json");
  SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, path.string() + ": frame 'images/0002.png': ");
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_transforms(dir, std::string(R"({"camera_angle_x": 0, "w": 2, "h": 1,
                                         "frames": [{"file_path": "p.png", "transform_matrix": )") +
                                            kLookDownMinusZ + "}]}"),
                       ErrorKind::FileFormat, "frame 'p.png': camera_angle_x: 0 is outside (0, pi) radians");
}

TEST(NerfstudioTransforms, RefusesAPoseThatIsNotARotation) {
  const auto path = camera_fixture("bad/transforms_scaled_pose.json");
  SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, path.string() + ": frame 'images/0001.png': ");
}

TEST(NerfstudioTransforms, RefusesMalformedFramesAndTransforms) {
  TempDir dir;
  const std::string pose = kLookDownMinusZ;
  struct Case {
    std::string json, fragment;
  };
  const Case cases[] = {
      {R"({"fl_x": 1, "frames": [{"file_path": "a.png", "transform_matrix": )" + pose + "}]}",
       "frame 'a.png': frames[0]: no image size"},
      {R"({"w": 4, "h": 4, "frames": [{"file_path": "a.png", "transform_matrix": )" + pose + "}]}",
       "frame 'a.png': frames[0]: no focal length"},
      {R"({"fl_x": 1, "w": 4, "h": 4, "frames": [{"file_path": "a.png", "transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]}]})",
       "frame 'a.png': frames[0].transform_matrix: the last row must be [0, 0, 0, 1]"},
      {R"({"fl_x": 1, "w": 4, "h": 4, "frames": [{"file_path": "a.png", "transform_matrix": [[1,0,0]]}]})",
       "frames[0].transform_matrix: expected 3 or 4 rows of 4 numbers, got 1 rows"},
      {R"({"fl_x": 1, "w": 4, "h": 4, "frames": [{"file_path": "a.png", "transform_matrix": )" + pose +
           R"(}, {"file_path": "a.png", "transform_matrix": )" + pose + "}]}",
       "frame 'a.png': frames[1]: a second frame with this file_path"},
      {R"({"fl_x": 1, "w": 4, "h": 4, "applied_scale": 2, "frames": [{"file_path": "a.png", "transform_matrix": )" +
           pose + "}]}",
       "applied_scale: an applied_scale other than 1 is not supported yet"},
      {R"({"fl_x": 1, "w": 4, "h": 4, "applied_transform": [[0,0,0,0],[0,0,0,0],[0,0,0,0]], "frames": [{"file_path": "a.png", "transform_matrix": )" +
           pose + "}]}",
       "applied_transform: the matrix is singular"},
      {R"({"fl_x": 1, "w": 4, "h": 4, "applied_transform": [[2,0,0,0],[0,2,0,0],[0,0,2,0]], "frames": [{"file_path": "a.png", "transform_matrix": )" +
           pose + "}]}",
       "applied_transform: the matrix is not rigid (its 3x3 part scales lengths by up to 2)"},
      {R"({"fl_x": 1, "w": 4, "h": 4, "frames": [{"transform_matrix": )" + pose + "}]}",
       "frames[0]: missing required key 'file_path'"},
  };
  for (const Case& c : cases) {
    const auto path = dir.write("t.json", c.json);
    SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, path.string() + ": ");
    SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, c.fragment);
  }
}

}  // namespace
}  // namespace sightline
