// Open3D PinholeCameraParameters / PinholeCameraTrajectory JSON: column-major matrices, integer
// pixel centres, names, and refusals naming the file and the camera.
#include <sightline/camera_files.hpp>

#include <gtest/gtest.h>

#include <sightline/error.hpp>
#include "tests/mesh/camera_files/camera_files_test_util.hpp"

namespace sightline {
namespace {

using testing::camera_fixture;
using testing::TempDir;

TEST(Open3dCamera, ParametersFileIsOneCameraNamedByItsStem) {
  const std::vector<NamedCamera> cameras = read_camera_file(camera_fixture("open3d_front.json"));
  ASSERT_EQ(cameras.size(), 1u);
  EXPECT_EQ(cameras[0].name, "open3d_front");
  const Camera& c = cameras[0].spec.camera;
  EXPECT_TRUE(cameras[0].spec.has_size);
  EXPECT_FALSE(cameras[0].spec.has_clip);
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  EXPECT_EQ(*c.pinhole, (Pinhole{520.5, 515.25, 320.0, 240.25, PixelCenters::Integer}));
}

TEST(Open3dCamera, MatricesAreColumnMajor) {
  TempDir dir;
  // K with every entry distinct where it may be non-zero; the extrinsic a rotation about z by 90
  // degrees (x_cam = y_world, y_cam = -x_world) and t = (1, 2, 10), both written column by column.
  const auto cameras = read_camera_file(dir.write("p.json", R"({"class_name": "PinholeCameraParameters",
      "intrinsic": {"width": 64, "height": 48, "intrinsic_matrix": [50, 0, 0, 0, 60, 0, 31.5, 23.5, 1]},
      "extrinsic": [0, -1, 0, 0,  1, 0, 0, 0,  0, 0, 1, 0,  1, 2, 10, 1]})"));
  const Camera& c = cameras[0].spec.camera;
  EXPECT_EQ(*c.pinhole, (Pinhole{50, 60, 31.5, 23.5, PixelCenters::Integer}));
  // World (3, 4, 0): camera (4 + 1, -3 + 2, 10) = (5, -1, 10): u = 50 * 0.5 + 31.5, v = 60 * -0.1 + 23.5.
  const std::vector<glm::dvec3> points{{3, 4, 0}};
  const auto uv = project_points(c, points);
  EXPECT_NEAR(uv[0].x, 56.5, 1e-9);
  EXPECT_NEAR(uv[0].y, 17.5, 1e-9);
}

TEST(Open3dCamera, TrajectoryEntriesAreNamedByIndex) {
  const std::vector<NamedCamera> cameras = read_camera_file(camera_fixture("open3d_trajectory.json"));
  ASSERT_EQ(cameras.size(), 2u);
  EXPECT_EQ(cameras[0].name, "0");
  EXPECT_EQ(cameras[1].name, "1");
  EXPECT_TRUE(cameras[0].spec.camera == read_camera_file(camera_fixture("open3d_front.json"))[0].spec.camera);
  EXPECT_EQ(cameras[1].spec.camera.width, 800);
}

TEST(Open3dCamera, RefusesAReflectionNamingTheCamera) {
  const auto path = camera_fixture("bad/open3d_reflection.json");
  SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, path.string() + ": camera '1': ");
}

TEST(Open3dCamera, RefusesMalformedParameters) {
  const auto short_matrix = camera_fixture("bad/open3d_short_matrix.json");
  SL_EXPECT_ERROR_KIND(read_camera_file(short_matrix), ErrorKind::FileFormat,
                       short_matrix.string() +
                           ": camera 'open3d_short_matrix': intrinsic.intrinsic_matrix: expected 9 numbers, got 8");
  TempDir dir;
  struct Case {
    std::string json, fragment;
  };
  const std::string intrinsic = R"("intrinsic": {"width": 4, "height": 4, "intrinsic_matrix": [2, 0, 0, 0, 2, 0, 1.5, 1.5, 1]})";
  const std::string extrinsic = R"("extrinsic": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1])";
  const Case cases[] = {
      {R"({"class_name": "PinholeCameraParameters", "version_major": 2, )" + intrinsic + ", " + extrinsic + "}",
       "camera 'p': version 2.0 is not supported (Open3D reads version 1.0)"},
      {R"({"class_name": "PinholeCameraParameters", )" + intrinsic + "}", "camera 'p': missing required key 'extrinsic'"},
      {R"({"class_name": "PinholeCameraParameters", "intrinsic": {"width": 4, "intrinsic_matrix": [2, 0, 0, 0, 2, 0, 1.5, 1.5, 1]}, )" +
           extrinsic + "}",
       "camera 'p': intrinsic: missing required key 'height'"},
      {R"({"class_name": "PinholeCameraParameters", "intrinsic": {"width": 4, "height": 4, "intrinsic_matrix": [2, 0, 0, 0.5, 2, 0, 1.5, 1.5, 1]}, )" +
           extrinsic + "}",
       "camera 'p': "},  // skew: camera_from_intrinsics refuses it
      {R"({"class_name": "PinholeCameraParameters", "focal": 3, )" + intrinsic + ", " + extrinsic + "}",
       "camera 'p': unknown top-level key 'focal'"},
      {R"({"class_name": "PinholeCameraTrajectory", "parameters": [{"class_name": "PinholeCameraTrajectory", )" +
           intrinsic + ", " + extrinsic + "}]}",
       "camera '0': parameters[0].class_name: expected \"PinholeCameraParameters\""},
  };
  for (const Case& c : cases) {
    const auto path = dir.write("p.json", c.json);
    SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, path.string() + ": " + c.fragment);
  }
}

}  // namespace
}  // namespace sightline
