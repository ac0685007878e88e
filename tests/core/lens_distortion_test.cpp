// Lens distortion: the inverse undoes OpenCV's forward map, each distorted pixel's ray projects
// back onto its centre, and distortions that fold the image or reach 90 degrees are refused.
#include "core/lens_distortion.hpp"

#include <gtest/gtest.h>
#include <random>

#include <sightline/error.hpp>

#include "core/view_transform.hpp"

namespace sightline {
namespace {

Distortion opencv(double k1, double k2, double p1, double p2, double k3) {
  Distortion d;
  d.k1 = k1, d.k2 = k2, d.p1 = p1, d.p2 = p2, d.k3 = k3;
  return d;
}

Distortion fisheye(double k1, double k2, double k3, double k4) {
  Distortion d;
  d.model = Distortion::Model::Fisheye;
  d.k1 = k1, d.k2 = k2, d.k3 = k3, d.k4 = k4;
  return d;
}

Camera distorted_camera(const Distortion& d, double f = 400.0) {
  CameraIntrinsics in;
  in.k[0][0] = f * 1.02;
  in.k[1][1] = f;
  in.k[2][0] = 330.0;
  in.k[2][1] = 228.0;
  in.pixel_centers = PixelCenters::Half;
  Camera c = camera_from_intrinsics(in, 640, 480, 0.1, 100.0);
  c.distortion = d;
  return c;
}

TEST(LensDistortion, UndistortInvertsOpenCvsForwardMap) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (const Distortion& d : {opencv(-0.21, 0.04, 0.001, -0.0015, -0.003), fisheye(0.03, -0.01, 0.002, -0.0005)}) {
    for (int i = 0; i < 500; ++i) {
      const glm::dvec2 p(u(rng), u(rng));
      const auto back = undistort_normalized(d, distort_normalized(d, p));
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(back->x, p.x, 1e-12);
      EXPECT_NEAR(back->y, p.y, 1e-12);
    }
  }
}

TEST(LensDistortion, EachPixelsRayProjectsBackOntoItsCentre) {
  for (const Distortion& d : {opencv(-0.21, 0.04, 0.001, -0.0015, -0.003), fisheye(0.03, -0.01, 0.002, -0.0005)}) {
    const Camera camera = distorted_camera(d);
    validate_camera(camera, "camera");
    const ViewTransform view = make_view_transform(camera);
    for (int y = 0; y < camera.height; y += 37)
      for (int x = 0; x < camera.width; x += 41) {
        const glm::dvec3 point = camera.eye + 3.0 * view.pixel_ray_direction(x, y);
        const glm::dvec2 uv = project_points(camera, std::span(&point, 1))[0];
        // Half convention: pixel x's centre is at u = x + 0.5.
        EXPECT_NEAR(uv.x, x + 0.5, 1e-9) << x << ", " << y;
        EXPECT_NEAR(uv.y, y + 0.5, 1e-9) << x << ", " << y;
      }
  }
}

void expect_refused(const Camera& camera, const std::string& fragment) {
  try {
    validate_camera(camera, "cam");
    FAIL() << "accepted; expected: " << fragment;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_NE(e.detail().find(fragment), std::string::npos) << e.what();
  }
}

TEST(LensDistortion, WhatCannotBeInvertedOverTheImageIsRefused) {
  expect_refused(distorted_camera(opencv(-1.0, 0, 0, 0, 0), 300.0), "folds the image");
  expect_refused(distorted_camera(fisheye(0, 0, 0, 0), 60.0), "90 degrees off axis");
  expect_refused(distorted_camera(fisheye(-0.6, 0, 0, 0), 300.0), "folds the image");
  Distortion nan = opencv(0.1, 0, 0, 0, 0);
  nan.k2 = std::nan("");
  expect_refused(distorted_camera(nan), "non-finite");
  Distortion mixed = fisheye(0.1, 0, 0, 0);
  mixed.p1 = 0.01;
  expect_refused(distorted_camera(mixed), "k1..k4 only");
  Camera look_at;
  look_at.distortion = opencv(0.1, 0, 0, 0, 0);
  expect_refused(look_at, "needs a calibrated K");
}

}  // namespace
}  // namespace sightline
