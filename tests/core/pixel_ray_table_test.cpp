// PixelRayTable gives every pixel's direction bit for bit as pixel_ray_direction does, for look-at,
// calibrated off-centre and distorted cameras of odd sizes (the ray caster's frames and the
// certified reference depend on it being the same ray).
#include "core/pixel_ray_table.hpp"

#include <gtest/gtest.h>

namespace sightline {
namespace {

Camera camera_of(int width, int height) {
  Camera c;
  c.eye = {3.25, -1.5, 7.125};
  c.target = {0.1, 0.2, -0.3};
  c.up = {0.1, 1.0, 0.05};
  c.fov_y_deg = 53.0;
  c.width = width;
  c.height = height;
  return c;
}

void expect_same_rays(const Camera& camera, const LensPoints* lens = nullptr) {
  const ViewTransform view = make_view_transform(camera);
  const PixelRayTable rays(view, lens);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const glm::dvec3 expected = view.pixel_ray_direction(x, y), got = rays(x, y);
      ASSERT_EQ(got.x, expected.x) << x << ", " << y;
      ASSERT_EQ(got.y, expected.y) << x << ", " << y;
      ASSERT_EQ(got.z, expected.z) << x << ", " << y;
    }
}

TEST(PixelRayTable, EveryDirectionIsBitIdenticalToPixelRayDirection) {
  expect_same_rays(camera_of(97, 61));
  Camera calibrated = camera_of(640, 479);
  calibrated.pinhole = Pinhole{869.1168824543141, 870.8551162192227, 331.7, 228.3, PixelCenters::Integer};
  expect_same_rays(calibrated);
  Camera distorted = calibrated;
  distorted.distortion = Distortion{.k1 = -0.21, .k2 = 0.05, .p1 = 1e-3, .p2 = -4e-4};
  expect_same_rays(distorted);
}

// A lens's points, made once, give the same rays for another pose of the same lens, and fit
// no other lens or image size.
TEST(PixelRayTable, LensPointsGiveTheSameRaysForEveryPoseOfTheirLens) {
  Camera distorted = camera_of(320, 203);
  distorted.pinhole = Pinhole{301.5, 298.25, 161.3, 99.8, PixelCenters::Half};
  distorted.distortion = Distortion{.model = Distortion::Model::Fisheye, .k1 = 0.04, .k2 = -0.01};
  const LensPoints lens = make_lens_points(make_view_transform(distorted));
  expect_same_rays(distorted, &lens);
  Camera moved = distorted;
  moved.eye = {-2.0, 4.0, 1.0};
  moved.target = {0.5, 0.0, 0.25};
  EXPECT_TRUE(lens.fit(make_view_transform(moved)));
  expect_same_rays(moved, &lens);
  Camera other_lens = distorted;
  other_lens.distortion->k1 = 0.05;
  EXPECT_FALSE(lens.fit(make_view_transform(other_lens)));
  expect_same_rays(other_lens, &lens);  // not used: each ray solved
  Camera other_size = distorted;
  other_size.width = 321;
  EXPECT_FALSE(lens.fit(make_view_transform(other_size)));
}

}  // namespace
}  // namespace sightline
