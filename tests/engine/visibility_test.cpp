// Visible triangles and per-face visibility against a brute-force count over the frames.
#include <sightline/visibility.hpp>

#include <gtest/gtest.h>
#include <set>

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

}  // namespace
}  // namespace sightline
