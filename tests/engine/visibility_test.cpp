// Visible triangles and per-face visibility against a brute-force count over the frames; views
// rendered several at once, whatever the thread count; progress on the calling thread; cancelling.
#include <sightline/visibility.hpp>

#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <thread>
#include <vector>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "tests/engine/test_scenes.hpp"

namespace sightline {
namespace {

using testing::default_camera;
using testing::default_scene;

TEST(Visibility, TheVisibleTrianglesAreTheFramesIdsSortedOnce) {
  const Renderer renderer(default_scene());
  const Frame frame = renderer.render(default_camera("main"), Method::ZBuffer).frame;
  const std::set<std::uint32_t> brute(frame.id.begin(), frame.id.end());
  std::vector<std::uint32_t> expected(brute.begin(), brute.end());
  expected.erase(std::remove(expected.begin(), expected.end(), kNoHit), expected.end());
  EXPECT_EQ(visible_triangles(frame), expected);
  EXPECT_FALSE(expected.empty());
}

TEST(Visibility, FaceCountsOverViewsEqualTheSumOfEachViewsSet) {
  const Renderer renderer(default_scene());
  std::vector<Camera> cameras;
  for (const char* name : {"main", "top", "grazing", "near_cut"}) cameras.push_back(default_camera(name, 96, 54));
  const FaceVisibility v = visible_faces(renderer, cameras, Method::ZBuffer, {}, true);
  ASSERT_EQ(v.views, 4u);
  ASSERT_EQ(v.per_view.size(), 4u);
  std::vector<std::uint32_t> brute(default_scene().triangles.size(), 0);
  for (const Camera& c : cameras) count_visible_triangles(renderer.render(c, Method::ZBuffer).frame, brute);
  EXPECT_EQ(v.views_seeing, brute);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(v.per_view[k], visible_triangles(renderer.render(cameras[k], Method::ZBuffer).frame));
  // The same with the painter: another method, the same per-view sets up to edge pixels.
  const FaceVisibility b = visible_faces(renderer, cameras, Method::Bsp);
  EXPECT_TRUE(b.per_view.empty());
  std::size_t differing = 0;
  for (std::size_t t = 0; t < brute.size(); ++t) differing += b.views_seeing[t] != brute[t];
  EXPECT_LT(differing, brute.size() / 20);
}

TEST(Visibility, ProgressCountsViewsAndCancels) {
  const Renderer renderer(default_scene());
  const std::vector<Camera> cameras(3, default_camera("main", 32, 18));
  EXPECT_THROW((void)visible_faces(renderer, cameras, Method::ZBuffer, {}, false,
                                   [](std::uint64_t done, std::uint64_t) { return done < 2; }),
               Cancelled);
}

// n cameras on a circle around the default scene, 160x120.
std::vector<Camera> orbit(int n) {
  const Bounds& b = default_scene().bounds;
  const double radius = b.diagonal();
  std::vector<Camera> cameras;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.141592653589793 * i / n;
    Camera c;
    c.target = b.center();
    c.eye = c.target + radius * glm::dvec3(std::cos(a), 0.4, std::sin(a));
    c.width = 160;
    c.height = 120;
    c.near = 0.01 * radius;
    c.far = 4.0 * radius;
    cameras.push_back(c);
  }
  return cameras;
}

// Views render several at once: the result must not depend on how they were spread.
TEST(Visibility, ManyViewsGiveTheCountsAndSetsOfFramesRenderedOneByOne) {
  const Renderer renderer(default_scene());
  const std::vector<Camera> cameras = orbit(12);
  const FaceVisibility v = visible_faces(renderer, cameras, Method::ZBuffer, {}, true);
  ASSERT_EQ(v.per_view.size(), cameras.size());
  std::vector<std::uint32_t> expected(default_scene().triangles.size(), 0);
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const Frame frame = renderer.render(cameras[i], Method::ZBuffer).frame;
    EXPECT_EQ(v.per_view[i], visible_triangles(frame)) << "view " << i;
    count_visible_triangles(frame, expected);
  }
  EXPECT_EQ(v.views_seeing, expected);
}

TEST(Visibility, ResultDoesNotDependOnTheThreadCount) {
  const Renderer renderer(default_scene());
  const std::vector<Camera> cameras = orbit(9);
  RenderOptions one;
  one.threads = 1;
  const FaceVisibility a = visible_faces(renderer, cameras, Method::ZBuffer, one, true);
  const FaceVisibility b = visible_faces(renderer, cameras, Method::ZBuffer, {}, true);
  EXPECT_EQ(a.views_seeing, b.views_seeing);
  EXPECT_EQ(a.per_view, b.per_view);
}

TEST(Visibility, ProgressRunsOnTheCallingThreadAndEndsWithEveryView) {
  const Renderer renderer(default_scene());
  const std::vector<Camera> cameras = orbit(40);
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::pair<std::uint64_t, std::uint64_t>> reports;
  bool other_thread = false;
  (void)visible_faces(renderer, cameras, Method::ZBuffer, {}, false, [&](std::uint64_t done, std::uint64_t total) {
    other_thread = other_thread || std::this_thread::get_id() != caller;
    reports.emplace_back(done, total);
    return true;
  });
  EXPECT_FALSE(other_thread);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().first, 40u);
  EXPECT_EQ(reports.back().second, 40u);
  for (std::size_t i = 1; i < reports.size(); ++i) EXPECT_LE(reports[i - 1].first, reports[i].first);
}

TEST(Visibility, CancellingStopsTheViewsNotYetStarted) {
  const Renderer renderer(default_scene());
  const std::vector<Camera> cameras = orbit(3000);
  std::uint64_t last = 0;
  EXPECT_THROW((void)visible_faces(renderer, cameras, Method::ZBuffer, {}, false,
                                   [&](std::uint64_t done, std::uint64_t) {
                                     last = done;
                                     return false;
                                   }),
               Cancelled);
  EXPECT_LT(last, 100u);
}

TEST(Visibility, AnInvalidCameraThrowsTheRenderersError) {
  const Renderer renderer(default_scene());
  std::vector<Camera> cameras = orbit(5);
  cameras[3].far = cameras[3].near;
  EXPECT_THROW((void)visible_faces(renderer, cameras), Error);
}

}  // namespace
}  // namespace sightline
