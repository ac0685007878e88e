// Rays and scenes beyond Embree's range are refused with an error, not handed to Embree (whose
// assertion aborts the process, and whose float32 products overflow into misses): a principal
// point far off, an eye far from the scene, a huge orthographic image, single rays with huge or
// non-finite components, and a scene scaled past 1e12.
#include "raycast/ray_range_p.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

#include <sightline/error.hpp>
#include "raycast/all_hits.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raycast {
namespace {

Scene unit_square() {
  Scene scene;
  scene.source = "test";
  testing::append_mesh(scene, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}, "square");
  return scene;
}

Camera small_view() {
  Camera camera;
  camera.eye = {0.0, 0.0, 5.0};
  camera.width = 32;
  camera.height = 24;
  return camera;
}

void expect_refused(const RayCaster& caster, const Camera& camera) {
  try {
    (void)caster.render(camera);
    FAIL() << "the camera was not refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("Embree"), std::string::npos) << e.what();
  }
}

TEST(RayRange, CamerasWhoseRaysEmbreeCannotTakeAreRefused) {
  const Scene scene = unit_square();
  const RayCaster caster(scene);
  EXPECT_GT(covered_pixels(caster.render(small_view())), 0u);  // the scene and the view are fine as they are

  Camera off_centre = small_view();
  off_centre.pinhole = Pinhole{50.0, 50.0, 1e20, 12.0};
  expect_refused(caster, off_centre);

  Camera far_eye = small_view();
  far_eye.eye = {1e19, 0.0, 5.0};
  far_eye.far = 1e20;
  expect_refused(caster, far_eye);

  Camera huge_image = small_view();
  huge_image.orthographic = Orthographic{1e27};
  expect_refused(caster, huge_image);

  Camera just_inside = small_view();
  just_inside.pinhole = Pinhole{50.0, 50.0, 1e10, 12.0};
  EXPECT_NO_THROW((void)caster.render(just_inside));
}

TEST(RayRange, ScenesBeyondEmbreesRangeAreRefusedNamingThem) {
  // A square 1e14 across: Embree's float products overflow and every ray missed it.
  Scene huge;
  huge.source = "huge.obj";
  testing::append_mesh(huge, {{-1e14, -1e14, 0}, {1e14, -1e14, 0}, {1e14, 1e14, 0}, {-1e14, 1e14, 0}}, {{0, 1, 2}, {0, 2, 3}},
                       "square");
  for (int caster = 0; caster < 2; ++caster) {
    try {
      if (caster == 0) (void)RayCaster(huge);
      else (void)AllHitsCaster(huge);
      FAIL() << "the scene was not refused";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
      EXPECT_EQ(e.subject(), "huge.obj");
      EXPECT_NE(std::string(e.what()).find("scale it down"), std::string::npos) << e.what();
    }
  }
  // Triangles 2e10 across seen from 1e17: edge^2 x distance overflows Embree's float products.
  Scene large;
  large.source = "large.obj";
  testing::append_mesh(large, {{-1e10, -1e10, 0}, {1e10, -1e10, 0}, {1e10, 1e10, 0}}, {{0, 1, 2}}, "triangle");
  const RayCaster large_caster(large);
  Camera near_it = small_view(), far_from_it = small_view();
  near_it.eye = {0.0, 0.0, 5e10};
  near_it.far = 1e11;
  far_from_it.eye = {0.0, 0.0, 1e17};
  far_from_it.far = 2e17;
  EXPECT_GT(covered_pixels(large_caster.render(near_it)), 0u);
  expect_refused(large_caster, far_from_it);
  // A square 2e-20 across: the products underflow.
  Scene tiny;
  tiny.source = "tiny.obj";
  testing::append_mesh(tiny, {{-1e-20, -1e-20, 0}, {1e-20, -1e-20, 0}, {1e-20, 1e-20, 0}}, {{0, 1, 2}}, "triangle");
  try {
    (void)RayCaster(tiny);
    FAIL() << "the tiny scene was not refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "tiny.obj");
    EXPECT_NE(std::string(e.what()).find("scale it up"), std::string::npos) << e.what();
  }
  // Far from the origin but small: the casters work relative to its centre.
  Scene far_away;
  far_away.source = "far.obj";
  testing::append_mesh(far_away, {{1e15, 0, 0}, {1e15 + 1, 0, 0}, {1e15, 1, 0}}, {{0, 1, 2}}, "triangle");
  EXPECT_NO_THROW((void)RayCaster(far_away));
}

TEST(RayRange, SingleRaysOutOfRangeAreRefusedByBothCasters) {
  const Scene scene = unit_square();
  const RayCaster caster(scene);
  const AllHitsCaster all_hits(scene);
  const ViewTransform view = make_view_transform(small_view());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [origin, direction] : {std::pair{glm::dvec3(0, 0, 5), glm::dvec3(0, 0, -1e30)},
                                          std::pair{glm::dvec3(1e30, 0, 5), glm::dvec3(0, 0, -1)},
                                          std::pair{glm::dvec3(0, nan, 5), glm::dvec3(0, 0, -1)}}) {
    EXPECT_THROW((void)caster.intersect(origin, direction, 0.0, 10.0), Error);
    EXPECT_THROW((void)all_hits.hits(view, origin, direction, 0.0, 10.0), Error);
  }
  ASSERT_TRUE(caster.intersect({0, 0, 5}, {0, 0, -1}, 0.0, 10.0).has_value());
  EXPECT_EQ(all_hits.hits(view, {0.5, -0.3, 5}, {0, 0, -1}, 0.0, 10.0).size(), 1u);
}

}  // namespace
}  // namespace sightline::raycast
