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

TEST(CameraIntrinsics, WhatThePinholeCannotExpressIsRefusedByName) {
  const CameraIntrinsics good = intrinsics_of(oblique_camera());
  CameraIntrinsics skew = good;
  skew.k[1][0] = 0.5;
  expect_refused(skew, "no skew");
  CameraIntrinsics rect = good;
  rect.k[0][0] *= 1.01;
  expect_refused(rect, "square");
  CameraIntrinsics off = good;
  off.k[2][0] += 3.0;
  expect_refused(off, "principal point");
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

}  // namespace
}  // namespace sightline
