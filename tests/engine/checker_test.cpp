// The Checker: every method passes on the default scene, a wrong frame is caught, colours of
// translucent meshes are compared, progress and cancellation work.
#include <sightline/checker.hpp>

#include <gtest/gtest.h>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "tests/engine/test_scenes.hpp"
#include "tests/support/calibrated_camera.hpp"

namespace sightline {
namespace {

using testing::default_camera;
using testing::default_scene;

std::vector<Method> checked_methods() {
  std::vector<Method> m;
  for (const Method method : all_methods())
    if (method != Method::RayCast) m.push_back(method);
  return m;
}

TEST(Checker, EveryMethodAgreesWithTheRayCasterOnTheDefaultScene) {
  const Renderer renderer(default_scene());
  const Checker checker(renderer);
  for (const char* name : {"main", "grazing", "inside_sphere"}) {
    const ViewCheck view = checker.check_view(name, default_camera(name, 240, 135), checked_methods());
    ASSERT_EQ(view.methods.size(), 5u);
    EXPECT_EQ(view.error_pixels(), 0u) << name;
    for (const MethodCheck& m : view.methods) {
      EXPECT_GT(m.comparison.stats.covered_reference, 0u);
      EXPECT_EQ(m.render_stats.method, m.method);
      // The default scene has a translucent veil: the painter's colour is checked too.
      EXPECT_EQ(m.color.has_value(), m.method == Method::Bsp) << method_name(m.method);
      if (m.color) {
        EXPECT_EQ(m.color->unexplained(), 0u);
      }
    }
  }
}

TEST(Checker, EveryMethodAgreesWithTheRayCasterThroughCalibratedCameras) {
  // fx != fy, the principal point off centre, both pixel-centre conventions.
  const Renderer renderer(default_scene());
  const Checker checker(renderer);
  int variant = 0;
  for (const char* name : {"main", "grazing", "inside_sphere"})
    for (int k = 0; k < 2; ++k, ++variant) {
      const Camera camera = testing::calibrated_variant(default_camera(name, 240, 135), variant);
      ASSERT_TRUE(camera.pinhole.has_value());
      const ViewCheck view = checker.check_view(name, camera, checked_methods());
      EXPECT_EQ(view.error_pixels(), 0u) << name << " variant " << variant;
      for (const MethodCheck& m : view.methods) {
        EXPECT_GT(m.comparison.stats.covered_reference, 0u);
        if (m.color) {
          EXPECT_EQ(m.color->unexplained(), 0u) << name << " variant " << variant;
        }
      }
    }
}

TEST(Checker, EveryMethodAgreesWithTheRayCasterThroughOrthographicCameras) {
  // Parallel rays: the certified reference, the pixel classes, the z-buffer, the BSP painter (its
  // order from the viewer's direction, its chords' planes parallel to the rays, its translucent
  // veil's colour against the all-hits reference), depth sort (its plane sides from the viewer's
  // direction, its projections separated by planes of parallel rays), scanline and Warnock.
  const Renderer renderer(default_scene());
  const Checker checker(renderer);
  const std::vector<Method> methods{Method::ZBuffer, Method::Bsp, Method::DepthSort, Method::Scanline, Method::Warnock};
  for (const char* name : {"main", "grazing", "inside_sphere", "top"}) {
    const Camera camera = testing::orthographic_variant(default_camera(name, 240, 135));
    const ViewCheck view = checker.check_view(name, camera, methods);
    EXPECT_EQ(view.error_pixels(), 0u) << name;
    ASSERT_EQ(view.methods.size(), methods.size());
    for (const MethodCheck& m : view.methods) {
      EXPECT_GT(m.comparison.stats.covered_reference, 1000u) << name;
      if (m.color) {
        EXPECT_EQ(m.color->unexplained(), 0u) << name << " first at " << m.color->unexplained_x << ", " << m.color->unexplained_y;
      }
    }
    EXPECT_TRUE(view.methods[1].color.has_value()) << name;
  }
  // A wrong frame is still caught.
  const Camera camera = testing::orthographic_variant(default_camera("main"));
  Frame frame = renderer.render(camera, Method::ZBuffer).frame;
  ASSERT_EQ(checker.compare(camera, frame).stats.all().error, 0u);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < frame.pixel_count(); i += 7)
    if (frame.id[i] != kNoHit && frame.id[i] != 0) frame.id[i] = 0, ++changed;
  ASSERT_GT(changed, 100u);
  EXPECT_GE(checker.compare(camera, frame).stats.all().error, changed * 9 / 10);
}

TEST(Checker, TheZBufferAgreesWithTheRayCasterThroughALens) {
  // The certified reference through a lens, the classes on the undistorted plane, the irregular
  // z-buffer: zero error pixels on every view through three lenses.
  const Renderer renderer(default_scene());
  const Checker checker(renderer);
  int variant = 0;
  for (const char* name : {"main", "grazing", "inside_sphere"})
    for (int k = 0; k < 3; ++k, ++variant) {
      const Camera camera = testing::lens_variant(default_camera(name, 240, 135), variant);
      const ViewCheck view = checker.check_view(name, camera, std::vector<Method>{Method::ZBuffer});
      ASSERT_EQ(view.methods.size(), 1u);
      EXPECT_EQ(view.error_pixels(), 0u) << name << " through lens " << variant;
      EXPECT_GT(view.methods[0].comparison.stats.covered_reference, 1000u) << name;
    }
  // What a lens does is seen: the pinhole frame of the same K is full of errors through the lens.
  const Camera lensed = testing::lens_variant(default_camera("main", 240, 135), 0);
  Camera pinhole = lensed;
  pinhole.distortion.reset();
  const Frame unlensed = renderer.render(pinhole, Method::ZBuffer).frame;
  EXPECT_GT(checker.compare(lensed, unlensed).stats.all().error, 1000u);
  // The other methods refuse it, naming themselves.
  try {
    (void)checker.check_view("main", lensed, std::vector<Method>{Method::Bsp});
    ADD_FAILURE() << "the BSP painter took a distorted camera";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("method bsp"), std::string::npos) << e.what();
  }
}

TEST(Checker, AFrameShowingTheWrongTriangleHasErrorPixels) {
  const Renderer renderer(default_scene());
  const Checker checker(renderer);
  const Camera camera = default_camera("main");
  Frame frame = renderer.render(camera, Method::ZBuffer).frame;
  EXPECT_EQ(checker.compare(camera, frame).stats.all().error, 0u);
  // Paint a block of the frame with one triangle that is not there: not an edge, not a tie.
  std::size_t changed = 0;
  for (int y = 30; y < 40; ++y)
    for (int x = 70; x < 80; ++x) {
      const std::size_t i = frame.index(x, y);
      if (frame.id[i] == kNoHit || frame.id[i] == 0) continue;
      frame.id[i] = 0;
      ++changed;
    }
  ASSERT_GT(changed, 20u);
  const FrameComparison c = checker.compare(camera, frame);
  EXPECT_GE(c.stats.all().error, changed - 4);  // a few may touch an edge of triangle 0 by chance
  ASSERT_FALSE(c.errors.empty());
  EXPECT_EQ(c.errors.front().method_id, 0u);
}

TEST(Checker, FramesOfAnotherSizeAreRefused) {
  const Renderer renderer(default_scene());
  const Checker checker(renderer);
  const Frame small = renderer.render(default_camera("main", 32, 18), Method::ZBuffer).frame;
  EXPECT_THROW((void)checker.compare(default_camera("main", 64, 36), small), Error);
}

TEST(Checker, ManyViewsReportProgressAndStopWhenItSaysSo) {
  const Renderer renderer(default_scene());
  const Checker checker(renderer);
  std::vector<std::pair<std::string, Camera>> views;
  for (const char* name : {"main", "top", "grazing"}) views.emplace_back(name, default_camera(name, 64, 36));
  std::vector<std::uint64_t> calls;
  const std::vector<Method> methods{Method::ZBuffer};
  const auto results = checker.check_views(views, methods, {}, [&](std::uint64_t done, std::uint64_t total) {
    EXPECT_EQ(total, 3u);
    calls.push_back(done);
    return true;
  });
  EXPECT_EQ(results.size(), 3u);
  EXPECT_EQ(calls, (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_THROW((void)checker.check_views(views, methods, {}, [](std::uint64_t done, std::uint64_t) { return done < 2; }),
               Cancelled);
}

TEST(Checker, TheSnapToleranceHalvesWithEveryBit) {
  EXPECT_NEAR(Checker::snap_tolerance_px(8) / Checker::snap_tolerance_px(9), 2.0, 1e-12);
  EXPECT_GT(Checker::snap_tolerance_px(8), std::sqrt(2.0) / 512.0);
}

}  // namespace
}  // namespace sightline
