// Cameras from OpenCV / Open3D intrinsics: a world point projected with K [R | t] lands where
// Sightline's view transform puts it, the round trip is exact to rounding, and what Sightline's
// pinhole cannot express is refused by name.
#include <sightline/camera.hpp>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <random>

#include <sightline/error.hpp>

#include "core/view_transform.hpp"

namespace sightline {
namespace {

Camera oblique_camera() {
  Camera c;
  c.eye = {3.0, -1.5, 7.0};
  c.target = {0.2, 0.4, -1.0};
  c.up = {0.1, 1.0, 0.2};
  c.fov_y_deg = 52.0;
  c.width = 640;
  c.height = 480;
  c.near = 0.1;
  c.far = 100.0;
  return c;
}

// OpenCV's projection of a world point: pixel coordinates with (0, 0) the top-left pixel's centre.
glm::dvec2 opencv_project(const CameraIntrinsics& in, const glm::dvec3& p) {
  const glm::dvec4 c = in.world_to_camera * glm::dvec4(p, 1.0);
  const glm::dvec3 uvw = in.k * glm::dvec3(c);
  return {uvw.x / uvw.z, uvw.y / uvw.z};
}

// Sightline's projection of the same point, in the same pixel coordinates.
glm::dvec2 sightline_project(const Camera& camera, const glm::dvec3& p) {
  const ViewTransform v = make_view_transform(camera);
  const ClipPoint c = v.to_clip(p);
  return {(c.x / c.w + 1.0) * 0.5 * camera.width - 0.5, (1.0 - c.y / c.w) * 0.5 * camera.height - 0.5};
}

TEST(CameraIntrinsics, OpenCvProjectionLandsOnSightlinesPixels) {
  const Camera camera = oblique_camera();
  const CameraIntrinsics in = intrinsics_of(camera);
  EXPECT_DOUBLE_EQ(in.k[2][0], 319.5);
  EXPECT_DOUBLE_EQ(in.k[2][1], 239.5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 p = camera.target + glm::dvec3(u(rng), u(rng), u(rng));
    const glm::dvec2 a = opencv_project(in, p), b = sightline_project(camera, p);
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
  }
}

TEST(CameraIntrinsics, TheRoundTripGivesTheSameViewTransform) {
  const Camera camera = oblique_camera();
  const Camera back = camera_from_intrinsics(intrinsics_of(camera), camera.width, camera.height, camera.near, camera.far);
  const ViewTransform a = make_view_transform(camera), b = make_view_transform(back);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.eye[k], b.eye[k], 1e-12);
    EXPECT_NEAR(a.forward[k], b.forward[k], 1e-12);
    EXPECT_NEAR(a.right[k], b.right[k], 1e-12);
    EXPECT_NEAR(a.up[k], b.up[k], 1e-12);
  }
  EXPECT_NEAR(a.scale_y, b.scale_y, 1e-12);
  EXPECT_NEAR(a.scale_x, b.scale_x, 1e-12);
}

TEST(CameraIntrinsics, TheIdentityExtrinsicLooksDownPlusZWithYDown) {
  CameraIntrinsics in;
  in.k = glm::dmat3(1.0);
  in.k[0][0] = in.k[1][1] = 500.0;
  in.k[2][0] = 319.5;
  in.k[2][1] = 239.5;
  const Camera c = camera_from_intrinsics(in, 640, 480, 0.1, 10.0);
  EXPECT_EQ(c.eye, glm::dvec3(0.0));
  EXPECT_NEAR(glm::length(glm::normalize(c.target - c.eye) - glm::dvec3(0, 0, 1)), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(c.up - glm::dvec3(0, -1, 0)), 0.0, 1e-15);
  EXPECT_NEAR(c.fov_y_deg, 2.0 * std::atan(240.0 / 500.0) * 180.0 / 3.14159265358979323846, 1e-12);
}

void expect_refused(const CameraIntrinsics& in, const std::string& problem) {
  try {
    (void)camera_from_intrinsics(in, 640, 480, 0.1, 10.0);
    FAIL() << "accepted: " << problem;
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "intrinsics");
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_NE(e.detail().find(problem), std::string::npos) << e.what();
  }
}

TEST(CameraIntrinsics, WhatIsNotAPinholeIsRefusedByName) {
  const CameraIntrinsics good = intrinsics_of(oblique_camera());
  CameraIntrinsics skew = good;
  skew.k[1][0] = 0.5;
  expect_refused(skew, "skew of 0.5");
  CameraIntrinsics flat = good;
  flat.k[1][1] = 0.0;
  expect_refused(flat, "fx and fy must be > 0");
  CameraIntrinsics negative = good;
  negative.k[0][0] = -500.0;
  expect_refused(negative, "fx and fy must be > 0");
  try {  // an unset size (Open3D's default intrinsic is -1 x -1) is named before K
    (void)camera_from_intrinsics(good, -1, -1, 0.1, 10.0);
    ADD_FAILURE() << "accepted a -1 x -1 image";
  } catch (const Error& e) {
    EXPECT_NE(e.detail().find("image size -1x-1 is outside 1..16384 per side"), std::string::npos) << e.what();
  }
  CameraIntrinsics nan_k = good;
  nan_k.k[2][0] = std::nan("");
  expect_refused(nan_k, "K has a non-finite entry");
  CameraIntrinsics scaled = good;
  scaled.world_to_camera[0] *= 2.0;
  expect_refused(scaled, "orthonormal");
  CameraIntrinsics mirrored = good;
  mirrored.world_to_camera[0] = -mirrored.world_to_camera[0];
  mirrored.world_to_camera[0][3] = 0.0;
  expect_refused(mirrored, "reflection");
  CameraIntrinsics nan = good;
  nan.world_to_camera[3][1] = std::nan("");
  expect_refused(nan, "non-finite");
}

// A calibrated K as real pipelines have it: fx != fy, the principal point well off centre.
CameraIntrinsics calibrated(PixelCenters centers) {
  CameraIntrinsics in = intrinsics_of(oblique_camera(), centers);
  in.k[0][0] = 869.1168824543141;
  in.k[1][1] = 870.8551162192227;
  in.k[2][0] += 41.3;
  in.k[2][1] -= 22.9;
  return in;
}

// OpenCV's projection with K stated in `centers`, moved to Integer (Sightline's pixel x has its
// centre at u = x there).
glm::dvec2 opencv_project_integer(const CameraIntrinsics& in, const glm::dvec3& p) {
  const glm::dvec2 uv = opencv_project(in, p);
  const double to_integer = in.pixel_centers == PixelCenters::Half ? 0.5 : 0.0;
  return uv - glm::dvec2(to_integer);
}

TEST(CameraIntrinsics, ACalibratedKProjectsWhereOpenCvDoesInBothConventions) {
  for (const PixelCenters centers : {PixelCenters::Integer, PixelCenters::Half}) {
    const CameraIntrinsics in = calibrated(centers);
    const Camera camera = camera_from_intrinsics(in, 640, 480, 0.1, 100.0);
    ASSERT_TRUE(camera.pinhole.has_value());
    EXPECT_EQ(camera.pinhole->pixel_centers, centers);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int i = 0; i < 200; ++i) {
      const glm::dvec3 p = oblique_camera().target + glm::dvec3(u(rng), u(rng), u(rng));
      const glm::dvec2 a = opencv_project_integer(in, p), b = sightline_project(camera, p);
      EXPECT_NEAR(a.x, b.x, 1e-9);
      EXPECT_NEAR(a.y, b.y, 1e-9);
      const glm::dvec3 points[] = {p};
      const glm::dvec2 projected = project_points(camera, points)[0];
      const glm::dvec2 stated = opencv_project(in, p);
      EXPECT_NEAR(projected.x, stated.x, 1e-9);
      EXPECT_NEAR(projected.y, stated.y, 1e-9);
    }
  }
}

TEST(CameraIntrinsics, OneCameraInTwoConventionsHasOneViewTransform) {
  const Camera integer = camera_from_intrinsics(calibrated(PixelCenters::Integer), 640, 480, 0.1, 100.0);
  CameraIntrinsics half = calibrated(PixelCenters::Integer);
  half.pixel_centers = PixelCenters::Half;
  half.k[2][0] += 0.5;
  half.k[2][1] += 0.5;
  const ViewTransform a = make_view_transform(integer), b = make_view_transform(camera_from_intrinsics(half, 640, 480, 0.1, 100.0));
  EXPECT_DOUBLE_EQ(a.shift_x, b.shift_x);
  EXPECT_DOUBLE_EQ(a.shift_y, b.shift_y);
  EXPECT_EQ(a.scale_x, b.scale_x);
  EXPECT_EQ(a.scale_y, b.scale_y);
  // The K read back in the other convention differs by exactly one half.
  EXPECT_DOUBLE_EQ(intrinsics_of(integer, PixelCenters::Half).k[2][0], half.k[2][0]);
  EXPECT_DOUBLE_EQ(intrinsics_of(integer, PixelCenters::Half).k[2][1], half.k[2][1]);
}

TEST(CameraIntrinsics, TheCalibratedRoundTripKeepsK) {
  const CameraIntrinsics in = calibrated(PixelCenters::Half);
  const CameraIntrinsics back = intrinsics_of(camera_from_intrinsics(in, 640, 480, 0.1, 100.0));
  EXPECT_EQ(back.pixel_centers, PixelCenters::Half);
  EXPECT_EQ(back.k, in.k);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(back.world_to_camera[c][r], in.world_to_camera[c][r], 1e-12);
}

TEST(CameraIntrinsics, AnOpenGlPoseIsTheOpenCvPoseWithYAndZFlipped) {
  const CameraIntrinsics in = calibrated(PixelCenters::Half);
  const Camera from_k = camera_from_intrinsics(in, 640, 480, 0.1, 100.0);
  // camera_to_world in OpenGL axes: columns right, up, backwards, eye.
  const glm::dmat3 rt = glm::transpose(glm::dmat3(in.world_to_camera));
  glm::dmat4 pose(1.0);
  pose[0] = glm::dvec4(rt[0], 0.0);
  pose[1] = glm::dvec4(-rt[1], 0.0);
  pose[2] = glm::dvec4(-rt[2], 0.0);
  pose[3] = glm::dvec4(from_k.eye, 1.0);
  const Camera from_pose = camera_from_pose(pose, *from_k.pinhole, 640, 480, 0.1, 100.0);
  const ViewTransform a = make_view_transform(from_k), b = make_view_transform(from_pose);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.eye[k], b.eye[k], 1e-12);
    EXPECT_NEAR(a.forward[k], b.forward[k], 1e-12);
    EXPECT_NEAR(a.up[k], b.up[k], 1e-12);
  }
  glm::dmat4 sheared = pose;
  sheared[1][0] += 0.01;
  try {
    (void)camera_from_pose(sheared, *from_k.pinhole, 640, 480, 0.1, 100.0);
    FAIL() << "a sheared pose was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "pose");
    EXPECT_NE(e.detail().find("camera_to_world's rotation part is not orthonormal"), std::string::npos) << e.what();
  }
}

TEST(CameraIntrinsics, AFocalLengthTooShortForAnImageIsRefused) {
  Camera c = camera_from_intrinsics(calibrated(PixelCenters::Integer), 640, 480, 0.1, 100.0);
  c.pinhole->fx = 1e-7;
  EXPECT_THROW(validate_camera(c, "c"), Error);
  c.pinhole->fx = 500.0;
  c.pinhole->cy = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate_camera(c, "c"), Error);
}

}  // namespace
}  // namespace sightline
