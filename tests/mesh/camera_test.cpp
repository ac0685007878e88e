#include <sightline/camera.hpp>

#include <cmath>
#include <glm/geometric.hpp>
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
  // With a calibrated K too: the size is the fault, not fx and fy (judged against it).
  c.pinhole = Pinhole{500.0, 500.0, 32.0, 24.0};
  c.width = 0;
  c.height = 480;
  expect_rejected(c, "image size 0x480 is outside 1..16384 per side");
}

TEST(Camera, RejectsFieldsOfViewTooNarrowForADoubleToResolveAPixel) {
  // A pixel under 1e-12 radians: its ray differs from its neighbour's in a double's last digits.
  Camera c = valid_camera();
  c.fov_y_deg = 1e-300;
  expect_rejected(c, "fov_y_deg must be in [1e-10, 180)");
  c.fov_y_deg = 1e-9;
  EXPECT_NO_THROW(validate_camera(c, "cam.json"));
  c.pinhole = Pinhole{1e30, 1e30, 32.0, 24.0};
  expect_rejected(c, "fx and fy must be within 1e-6..1e12 times the image's width and height");
  c.pinhole = Pinhole{64e12, 48e12, 32.0, 24.0};
  EXPECT_NO_THROW(validate_camera(c, "cam.json"));
  c.pinhole->fy = 48e12 * 1.01;
  expect_rejected(c, "fx and fy must be within");
}

TEST(Camera, RejectsNonFiniteEye) {
  Camera c = valid_camera();
  c.eye.x = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(c, "finite");
}

TEST(Camera, AnOrthographicCameraNeedsAPositiveFinitePixelSizeAndNoPinhole) {
  Camera camera = valid_camera();
  camera.orthographic = Orthographic{0.01};
  EXPECT_NO_THROW(validate_camera(camera, "cam.json"));
  camera.fov_y_deg = 500.0;  // unused by an orthographic camera
  EXPECT_NO_THROW(validate_camera(camera, "cam.json"));
  for (const double bad : {0.0, -0.5, std::nan(""), HUGE_VAL, 1e-320, 1e306}) {
    camera.orthographic = Orthographic{bad};
    expect_rejected(camera, "orthographic pixel_size must be a positive finite number");
  }
  camera.orthographic = Orthographic{0.01};
  camera.pinhole = Pinhole{50.0, 50.0, 31.5, 23.5, PixelCenters::Integer};
  expect_rejected(camera, "an orthographic camera takes no calibrated K");
  EXPECT_NO_THROW(orthographic_camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 0.5, 8, 8, 0.1, 10.0));
  EXPECT_THROW(orthographic_camera({0, 0, 5}, {0, 0, 5}, {0, 1, 0}, 0.5, 8, 8, 0.1, 10.0), Error);
}

TEST(Camera, AnOrthographicCameraProjectsAlongTheViewAndHasNoK) {
  // Looking down -Z from (1, 2, 5), pixels of 0.5: a point 1.5 right and 0.5 up of the eye's line
  // of sight lands 3 pixels right and 1 up of the image centre, whatever its depth.
  const Camera camera = orthographic_camera({1, 2, 5}, {1, 2, 0}, {0, 1, 0}, 0.5, 8, 6, 0.1, 10.0);
  const std::vector<glm::dvec3> points{{2.5, 2.5, 3.0}, {2.5, 2.5, -40.0}, {1, 2, 0}};
  const std::vector<glm::dvec2> uv = project_points(camera, points);
  ASSERT_EQ(uv.size(), 3u);
  EXPECT_EQ(uv[0], glm::dvec2(3.5 + 3.0, 2.5 - 1.0));
  EXPECT_EQ(uv[1], uv[0]);
  EXPECT_EQ(uv[2], glm::dvec2(3.5, 2.5));
  EXPECT_THROW((void)intrinsics_of(camera), Error);
  EXPECT_THROW((void)pinhole_of(camera, PixelCenters::Half), Error);
}

TEST(CameraFit, ABoxIsFramedTheSameAtAnyScale) {
  // A scene 1e-10 across at the origin is framed as one 1 across (an absolute floor on the radius
  // once put its camera five times too far), down to 1e-40 across.
  const auto framed_distance = [](double scale) {
    Bounds box;
    box.extend(glm::dvec3(-1, -0.5, -2) * scale);
    box.extend(glm::dvec3(1, 0.5, 2) * scale);
    const Camera c = frame_bounds(box, 320, 200);
    validate_camera(c, "auto");
    return glm::length(c.eye - c.target) / scale;
  };
  const double unit = framed_distance(1.0);
  for (const double scale : {1e-10, 1e-20, 1e-40, 1e10}) EXPECT_NEAR(framed_distance(scale), unit, 1e-9 * unit) << scale;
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
