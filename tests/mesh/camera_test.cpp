#include <sightline/camera.hpp>

#include <gtest/gtest.h>

#include "mesh/camera_fit.hpp"
#include <sightline/error.hpp>

namespace sightline {
namespace {

Camera valid_camera() {
  Camera camera;
  camera.eye = {0, 0, 5};
  camera.target = {0, 0, 0};
  camera.width = 64;
  camera.height = 48;
  camera.near = 0.1;
  camera.far = 10;
  return camera;
}

void expect_rejected(const Camera& camera, const std::string& fragment) {
  try {
    validate_camera(camera, "cam.json");
    FAIL() << "camera accepted, expected: " << fragment;
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "cam.json");
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument) << e.what();
  }
}

TEST(Camera, ValidCameraIsAccepted) { EXPECT_NO_THROW(validate_camera(valid_camera(), "cam.json")); }

TEST(Camera, RejectsEyeEqualToTarget) {
  Camera c = valid_camera();
  c.eye = c.target;
  expect_rejected(c, "eye equals target");
}

TEST(Camera, RejectsUpParallelToViewDirection) {
  Camera c = valid_camera();
  c.up = {0, 0, -3};
  expect_rejected(c, "parallel");
}

TEST(Camera, RejectsNonPositiveNear) {
  Camera c = valid_camera();
  c.near = 0;
  expect_rejected(c, "near must be > 0");
}

TEST(Camera, RejectsFarNotBeyondNear) {
  Camera c = valid_camera();
  c.far = c.near;
  expect_rejected(c, "far must be > near");
}

TEST(Camera, RejectsZeroAndAbsurdImageSizes) {
  Camera c = valid_camera();
  c.width = 0;
  expect_rejected(c, "image size");
  c.width = 64;
  c.height = kMaxImageSide + 1;
  expect_rejected(c, "image size");
}

TEST(Camera, RejectsNonFiniteEye) {
  Camera c = valid_camera();
  c.eye.x = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(c, "finite");
}

TEST(CameraFit, FramedCameraSeesTheWholeBoxWithinClipPlanes) {
  Bounds box;
  box.extend({-1, -2, -3});
  box.extend({4, 5, 6});
  const Camera c = frame_bounds(box, 320, 200);
  EXPECT_NO_THROW(validate_camera(c, "auto"));
  EXPECT_FALSE(box.contains(c.eye));
  EXPECT_LE(c.near, box.distance_to(c.eye));
  EXPECT_GE(c.far, box.farthest_distance(c.eye));
}

}  // namespace
}  // namespace sightline
