// visible_faces (sightline/visibility.hpp): views rendered several at once give the counts and
// per-view sets of rendering them one by one, whatever the thread count; progress runs on the
// calling thread and ends with every view; false cancels.
#include <sightline/visibility.hpp>

#include <cmath>
#include <gtest/gtest.h>
#include <thread>
#include <vector>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

const Renderer& default_renderer() {
  static const Renderer renderer(load_scene(testing::data_dir() / "default" / "scene.json"));
  return renderer;
}

// n cameras on a circle around the default scene, 160x120.
std::vector<Camera> orbit(int n) {
  const Bounds& b = default_renderer().scene().bounds;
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

TEST(VisibleFaces, CountsAndSetsEqualTheFramesRenderedOneByOne) {
  const Renderer& renderer = default_renderer();
  const std::vector<Camera> cameras = orbit(12);
  const FaceVisibility v = visible_faces(renderer, cameras, Method::ZBuffer, {}, true);
  ASSERT_EQ(v.views, cameras.size());
  ASSERT_EQ(v.per_view.size(), cameras.size());
  std::vector<std::uint32_t> expected(renderer.scene().triangles.size(), 0);
  RenderOptions ids_only;
  ids_only.color = false;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const Frame frame = renderer.render(cameras[i], Method::ZBuffer, ids_only).frame;
    EXPECT_EQ(v.per_view[i], visible_triangles(frame)) << "view " << i;
    count_visible_triangles(frame, expected);
  }
  EXPECT_EQ(v.views_seeing, expected);
}

TEST(VisibleFaces, ResultDoesNotDependOnTheThreadCount) {
  const std::vector<Camera> cameras = orbit(9);
  RenderOptions one;
  one.threads = 1;
  const FaceVisibility a = visible_faces(default_renderer(), cameras, Method::ZBuffer, one, true);
  const FaceVisibility b = visible_faces(default_renderer(), cameras, Method::ZBuffer, {}, true);
  EXPECT_EQ(a.views_seeing, b.views_seeing);
  EXPECT_EQ(a.per_view, b.per_view);
}

TEST(VisibleFaces, ProgressRunsOnTheCallingThreadAndEndsWithEveryView) {
  const std::vector<Camera> cameras = orbit(40);
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::pair<std::uint64_t, std::uint64_t>> reports;
  bool other_thread = false;
  (void)visible_faces(default_renderer(), cameras, Method::ZBuffer, {}, false, [&](std::uint64_t done, std::uint64_t total) {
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

TEST(VisibleFaces, ProgressReturningFalseThrowsCancelled) {
  const std::vector<Camera> cameras = orbit(3000);
  std::uint64_t last = 0;
  EXPECT_THROW((void)visible_faces(default_renderer(), cameras, Method::ZBuffer, {}, false,
                                   [&](std::uint64_t done, std::uint64_t) {
                                     last = done;
                                     return false;
                                   }),
               Cancelled);
  EXPECT_LT(last, cameras.size());
}

TEST(VisibleFaces, InvalidCameraThrowsTheRenderersError) {
  std::vector<Camera> cameras = orbit(5);
  cameras[3].far = cameras[3].near;
  EXPECT_THROW((void)visible_faces(default_renderer(), cameras), Error);
}

}  // namespace
}  // namespace sightline
