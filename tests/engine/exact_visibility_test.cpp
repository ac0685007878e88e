// visible_faces in exact mode: a superset of what pixel centres see, with areas that add up to
// the covered image; sub-pixel triangles that sampling misses; the same at any thread count;
// cameras checked and progress honoured as in the sampled mode.
#include <sightline/visibility.hpp>

#include <gtest/gtest.h>
#include <algorithm>
#include <numeric>
#include <vector>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "core/view_transform.hpp"
#include "mesh/scene_builder.hpp"
#include "tests/engine/test_scenes.hpp"
#include "tests/support/calibrated_camera.hpp"

namespace sightline {
namespace {

using testing::default_camera;
using testing::default_scene;

FaceVisibilityOptions exact(bool per_view = true, int threads = 0) {
  FaceVisibilityOptions o;
  o.mode = FaceMode::Exact;
  o.per_view = per_view;
  o.render.threads = threads;
  return o;
}

std::vector<Camera> default_views() {
  std::vector<Camera> cameras;
  for (const char* name : {"main", "top", "grazing", "near_cut"}) cameras.push_back(default_camera(name, 96, 54));
  return cameras;
}

void expect_a_superset_of_the_sampled_faces(const std::vector<Camera>& cameras) {
  const Renderer renderer(default_scene());
  const FaceVisibility e = visible_faces(renderer, cameras, exact());
  const FaceVisibility s = visible_faces(renderer, cameras, Method::ZBuffer, {}, true);
  ASSERT_EQ(e.per_view.size(), cameras.size());
  std::size_t extra = 0;
  for (std::size_t v = 0; v < cameras.size(); ++v) {
    ASSERT_EQ(e.per_view_area[v].size(), e.per_view[v].size());
    EXPECT_TRUE(std::includes(e.per_view[v].begin(), e.per_view[v].end(), s.per_view[v].begin(), s.per_view[v].end()))
        << "view " << v;
    extra += e.per_view[v].size() - s.per_view[v].size();
    // A triangle that wins a pixel centre of a 96x54 frame has visible area (nearly always well
    // above B); every area is positive and the total is at most the image.
    const double total = std::accumulate(e.per_view_area[v].begin(), e.per_view_area[v].end(), 0.0);
    EXPECT_LE(total, 96.0 * 54.0 * (1 + 1e-12) + e.error_bound_px2[v]);
    for (double a : e.per_view_area[v]) EXPECT_GT(a, 0.0);
  }
  EXPECT_GT(extra, 0u);  // sub-pixel and sliver triangles of the default scene
  for (std::size_t t = 0; t < e.views_seeing.size(); ++t) {
    EXPECT_GE(e.views_seeing[t], s.views_seeing[t]) << t;
    double sum = 0.0, largest = 0.0;
    std::uint32_t at = kNoView;
    for (std::size_t v = 0; v < cameras.size(); ++v) {
      const auto it = std::lower_bound(e.per_view[v].begin(), e.per_view[v].end(), static_cast<std::uint32_t>(t));
      if (it == e.per_view[v].end() || *it != t) continue;
      const double a = e.per_view_area[v][static_cast<std::size_t>(it - e.per_view[v].begin())];
      sum += a;
      if (a > largest) largest = a, at = static_cast<std::uint32_t>(v);
    }
    EXPECT_EQ(e.area_sum[t], sum) << t;
    EXPECT_EQ(e.area_max[t], largest) << t;
    EXPECT_EQ(e.area_max_view[t], at) << t;
  }
}

TEST(ExactVisibility, EveryTriangleAPixelCentreSeesIsInTheExactSetWithItsArea) {
  expect_a_superset_of_the_sampled_faces(default_views());
}

TEST(ExactVisibility, TheSameThroughOrthographicCameras) {
  std::vector<Camera> cameras = default_views();
  for (Camera& c : cameras) c = testing::orthographic_variant(c);
  expect_a_superset_of_the_sampled_faces(cameras);
}

TEST(ExactVisibility, AWallFillingTheViewHasTheWholeImageAndSubPixelTrianglesBeforeItAreAllFound) {
  // 20 x 20 triangles a fifth of a pixel across, between pixel centres, in front of a wall.
  Scene scene;
  scene.source = "sub-pixel grid";
  append_mesh(scene, {{-50, -50, -1}, {50, -50, -1}, {50, 50, -1}, {-50, 50, -1}}, {{0, 1, 2}, {0, 2, 3}}, "wall");
  Camera camera;
  camera.eye = {0, 0, 10};
  camera.target = {0, 0, 0};
  camera.fov_y_deg = 30.0;
  camera.width = camera.height = 64;
  camera.near = 0.5;
  camera.far = 100;
  const ViewTransform view = make_view_transform(camera);
  const double pixel = 2.0 * 10.0 / (view.scale_y * 64);  // world size of a pixel at z = 0
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      // Corner at a pixel corner (pixel centres sit half a pixel away): no centre is covered.
      const double x = (i - 10) * 2 * pixel + 0.02 * pixel, y = (j - 10) * 2 * pixel + 0.02 * pixel;
      const auto first = static_cast<std::uint32_t>(v.size());
      v.insert(v.end(), {{x, y, 0}, {x + 0.2 * pixel, y, 0}, {x, y + 0.2 * pixel, 0}});
      t.push_back({first, first + 1, first + 2});
    }
  append_mesh(scene, v, t, "specks");
  const Renderer renderer(scene);
  const std::vector<Camera> cameras{camera};
  const FaceVisibility e = visible_faces(renderer, cameras, exact());
  const FaceVisibility s = visible_faces(renderer, cameras, Method::ZBuffer, {}, true);
  ASSERT_EQ(e.per_view[0].size(), 402u);  // the wall's two triangles and every speck
  EXPECT_EQ(s.per_view[0].size(), 2u);    // pixel centres see the wall alone
  const double speck = 0.5 * 0.2 * 0.2;   // px^2
  for (std::size_t k = 2; k < 402; ++k) EXPECT_NEAR(e.per_view_area[0][k], speck, 1e-6) << k;
  const double total = std::accumulate(e.per_view_area[0].begin(), e.per_view_area[0].end(), 0.0);
  EXPECT_NEAR(total, 64.0 * 64.0, e.error_bound_px2[0] + 1e-9);
}

TEST(ExactVisibility, TheResultIsTheSameAtOneAndTwoThreads) {
  const Renderer renderer(default_scene());
  const std::vector<Camera> cameras = default_views();
  FaceVisibilityOptions one = exact(true, 1), two = exact(true, 2);
  one.solid_angle = two.solid_angle = true;
  const FaceVisibility a = visible_faces(renderer, cameras, one), b = visible_faces(renderer, cameras, two);
  EXPECT_EQ(a.views_seeing, b.views_seeing);
  EXPECT_EQ(a.per_view, b.per_view);
  EXPECT_EQ(a.per_view_area, b.per_view_area);
  EXPECT_EQ(a.per_view_solid_angle, b.per_view_solid_angle);
  EXPECT_EQ(a.area_sum, b.area_sum);
  EXPECT_EQ(a.error_bound_px2, b.error_bound_px2);
  ASSERT_EQ(a.per_view_solid_angle.size(), cameras.size());
  for (double sr : a.per_view_solid_angle[0]) EXPECT_GT(sr, 0.0);
}

TEST(ExactVisibility, BadCamerasAreRefusedAndProgressCancels) {
  const Renderer renderer(default_scene());
  std::vector<Camera> cameras = default_views();
  Camera distorted = cameras[0];
  distorted.pinhole = Pinhole{100, 100, 48, 27, PixelCenters::Half};
  distorted.distortion = Distortion{.k1 = 0.1};
  const std::vector<Camera> with_lens{cameras[0], distorted};
  EXPECT_THROW(visible_faces(renderer, with_lens, exact()), Error);
  // Parallel rays span no solid angle: areas only.
  const std::vector<Camera> parallel{testing::orthographic_variant(cameras[0])};
  FaceVisibilityOptions solid = exact();
  solid.solid_angle = true;
  EXPECT_THROW(visible_faces(renderer, parallel, solid), Error);
  EXPECT_NO_THROW(visible_faces(renderer, parallel, exact()));
  Camera broken = cameras[0];
  broken.width = 0;
  const std::vector<Camera> with_broken{broken};
  EXPECT_THROW(visible_faces(renderer, with_broken, exact()), Error);
  std::vector<std::uint64_t> seen;
  EXPECT_THROW(visible_faces(renderer, cameras, exact(false, 1),
                             [&](std::uint64_t done, std::uint64_t) {
                               seen.push_back(done);
                               return false;
                             }),
               Cancelled);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_LT(seen[0], cameras.size());
}

}  // namespace
}  // namespace sightline
