// transforms.json (nerfstudio, instant-ngp): per-frame overrides, camera_angle_x, applied_transform
// undone, and malformed frames refused naming the file and the frame.
#include <sightline/camera_files.hpp>

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

#include <sightline/error.hpp>
#include "tests/mesh/camera_files/camera_files_test_util.hpp"

namespace sightline {
namespace {

using testing::camera_fixture;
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

TEST(NerfstudioTransforms, RefusesLensDistortionAndFisheyes) {
  const auto distorted = camera_fixture("bad/transforms_distorted.json");
  SL_EXPECT_ERROR_KIND(read_camera_file(distorted), ErrorKind::FileFormat,
                       distorted.string() +
                           ": frame 'images/0001.png': k1: camera model OPENCV with k1 = 0.1: lens distortion is not "
                           "supported yet");
  SL_EXPECT_ERROR_KIND(read_camera_file(camera_fixture("bad/transforms_fisheye.json")), ErrorKind::FileFormat,
                       "frame 'images/0001.png': camera_model: camera model OPENCV_FISHEYE is a fisheye");
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_transforms(dir, std::string(R"({"camera_model": "EQUIRECTANGULAR", "fl_x": 1, "w": 2, "h": 1,
                                         "frames": [{"file_path": "p.png", "transform_matrix": )") +
                                            kLookDownMinusZ + "}]}"),
                       ErrorKind::FileFormat, "camera model EQUIRECTANGULAR is not a pinhole model");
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
