// The memory budget holds on every path: a budget one byte below what a call needs refuses it
// with a message saying what for (and leaves the frame unmade); the exact need lets it run. The
// need is what an unconstrained call reports (RenderStats::memory_bytes), measured on a fresh
// Renderer each time so that the BVH and BSP builds are counted alike.
#include <sightline/renderer.hpp>

#include <functional>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sightline/checker.hpp>
#include <sightline/error.hpp>
#include <sightline/visibility.hpp>

#include "tests/engine/test_scenes.hpp"

namespace sightline {
namespace {

using testing::default_camera;
using testing::default_scene;

std::uint64_t frame_bytes_of(const Camera& c) { return static_cast<std::uint64_t>(c.width) * c.height * 8; }

RenderOptions with_budget(RenderOptions o, std::uint64_t bytes) {
  o.memory_budget_bytes = bytes;
  return o;
}

void expect_refused(const std::function<void()>& call, const std::string& what) {
  try {
    call();
    ADD_FAILURE() << what << ": ran past its budget";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded) << e.what();
    EXPECT_NE(std::string(e.what()).find(" budget"), std::string::npos) << what << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find("needs"), std::string::npos) << what << ": " << e.what();
  }
}

// Renders `method` with the given options: the need, then just below it, then exactly it.
void expect_budget_holds(Method method, RenderOptions options, const Camera& camera) {
  options.threads = 1;  // the same work (and the same allocations) in every run
  const RenderResult free_run = Renderer(default_scene()).render(camera, method, options);
  const std::uint64_t need = free_run.stats.memory_bytes;
  ASSERT_GT(need, frame_bytes_of(camera)) << method_name(method);
  expect_refused([&] { (void)Renderer(default_scene()).render(camera, method, with_budget(options, need - 1)); },
                 std::string(method_name(method)));
  const RenderResult fits = Renderer(default_scene()).render(camera, method, with_budget(options, need));
  EXPECT_EQ(fits.frame.id, free_run.frame.id) << method_name(method);
  EXPECT_EQ(fits.stats.memory_bytes, need) << method_name(method);
}

TEST(MemoryBudget, EveryMethodRefusesOneByteBelowItsNeedAndRunsAtIt) {
  const Camera camera = default_camera("main", 96, 54);
  for (const Method m : all_methods()) expect_budget_holds(m, {}, camera);
  RenderOptions reference;
  reference.experimental.raster = RasterPath::Reference;
  expect_budget_holds(Method::ZBuffer, reference, camera);
  RenderOptions no_colour;
  no_colour.color = false;
  expect_budget_holds(Method::ZBuffer, no_colour, camera);
  RenderOptions layers;
  layers.record_layers = true;
  expect_budget_holds(Method::Bsp, layers, camera);
}

TEST(MemoryBudget, AHugeFrameIsRefusedUpFrontOnTheFastPath) {
  // The case: the default fast z-buffer ignored the budget for its reused frames.
  const Renderer renderer(default_scene());
  RenderOptions options;
  options.memory_budget_bytes = std::uint64_t{1000} << 20;
  try {
    (void)renderer.render(default_camera("main", 16384, 16384), Method::ZBuffer, options);
    FAIL() << "rendered a 16384x16384 frame within 1000 MiB";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded) << e.what();
    EXPECT_EQ(e.subject(), "image");
    EXPECT_NE(e.detail().find("for a 16384x16384 frame, more than the 1000 MiB budget"), std::string::npos) << e.what();
  }
}

TEST(MemoryBudget, ThePaintersPictureIsRefusedBeforeTheTreeIsBuilt) {
  // A picture that cannot fit is said at once, not after seconds of building the tree.
  const Renderer renderer(default_scene());
  RenderOptions options;
  options.memory_budget_bytes = std::uint64_t{100} << 20;
  try {
    (void)renderer.render(default_camera("main", 4096, 4096), Method::Bsp, options);
    FAIL() << "painted a 4096x4096 picture within 100 MiB";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded) << e.what();
    EXPECT_NE(e.detail().find("the painter's 4096x4096 frame"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(renderer.has_bsp());
}

TEST(MemoryBudget, AntiAliasingRefusesOneByteBelowItsNeed) {
  const Camera camera = default_camera("main", 64, 36);
  for (const char* pattern : {"exact", "grid:4", "jitter:4"}) {
    AntiAliasing aa;
    aa.exact = std::string(pattern) == "exact";
    if (!aa.exact) {
      aa.sampling.pattern = std::string(pattern) == "grid:4" ? SamplePattern::Grid : SamplePattern::Jitter;
      aa.sampling.samples = 4;
    }
    RenderOptions options;
    options.threads = 1;
    const std::uint64_t need = Renderer(default_scene()).antialias(camera, aa, options).stats.memory_bytes;
    expect_refused([&] { (void)Renderer(default_scene()).antialias(camera, aa, with_budget(options, need - 1)); }, pattern);
    EXPECT_NO_THROW((void)Renderer(default_scene()).antialias(camera, aa, with_budget(options, need))) << pattern;
  }
}

TEST(MemoryBudget, TheBspBuildCountsItsFragments) {
  BspBuildOptions options;
  options.memory_budget_bytes = 64 << 10;  // far below the default scene's fragments
  try {
    (void)BspTree::build(default_scene(), options);
    FAIL() << "built the tree within 64 KiB";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded) << e.what();
    EXPECT_NE(e.detail().find("the BSP build"), std::string::npos) << e.what();
  }
  options.memory_budget_bytes = 256 << 20;
  EXPECT_NO_THROW((void)BspTree::build(default_scene(), options));
}

void expect_kept_refused(const std::function<void()>& call, const std::string& what) {
  try {
    call();
    ADD_FAILURE() << what << ": kept more than its budget";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded) << e.what();
    EXPECT_NE(e.detail().find("kept until the end"), std::string::npos) << what << ": " << e.what();
  }
}

TEST(MemoryBudget, ManyViewsCountWhatTheyKeep) {
  const Renderer renderer(default_scene());
  const Checker checker(renderer);
  // Each 640x480 view renders within 10 MiB; sixteen views' per-pixel classes (3 methods) do not.
  std::vector<std::pair<std::string, Camera>> views;
  for (int k = 0; k < 16; ++k) views.emplace_back(fmt::format("v{}", k), default_camera("main", 640, 480));
  CheckOptions options;
  options.render.memory_budget_bytes = 10 << 20;
  const std::vector<Method> methods{Method::ZBuffer, Method::Scanline, Method::Warnock};
  EXPECT_NO_THROW((void)checker.check_view("one", views[0].second, methods, options));
  expect_kept_refused([&] { (void)checker.check_views(views, methods, options); }, "check_views");
  // Small views fit in 1.25 MiB each; enough views' visible sets do not.
  RenderOptions tight;
  tight.memory_budget_bytes = 1280 << 10;
  const Camera small = default_camera("main", 48, 27);
  const std::size_t per_view = 4 * visible_triangles(renderer.render(small, Method::ZBuffer).frame).size() + 24;
  const std::vector<Camera> cameras(tight.memory_budget_bytes / per_view + 2, small);
  EXPECT_NO_THROW((void)visible_faces(renderer, std::span(cameras).first(10), Method::ZBuffer, tight, true));
  expect_kept_refused([&] { (void)visible_faces(renderer, cameras, Method::ZBuffer, tight, true); }, "visible_faces");
}

TEST(MemoryBudget, LoadingAScenePastTheBudgetNamesTheMeshFile) {
  try {
    (void)load_scene(testing::data_dir() / "default" / "scene.json", 4096);
    FAIL() << "loaded the default scene within 4 KiB";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded) << e.what();
    // A budget under a MiB is given in KiB (it read "0 MiB").
    EXPECT_NE(std::string(e.what()).find("more than the 4 KiB budget"), std::string::npos) << e.what();
    EXPECT_NE(e.subject().find("data/default/"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sightline
