// run_view against independent oracles: the visible set is the set of ids in the frame (a
// std::set, not the engine's bitmap), the other methods' differences are set differences, and a
// camera the engine refuses becomes an error record.
#include "survey/run_view.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <iterator>
#include <random>
#include <set>

#include <sightline/visibility.hpp>

#include "tests/support/test_paths.hpp"

namespace sightline::survey {
namespace {

const Renderer& default_renderer() {
  static const Renderer renderer(load_scene(testing::data_dir() / "default" / "scene.json"));
  return renderer;
}

std::vector<std::uint32_t> ids_by_set(const Frame& frame) {
  std::set<std::uint32_t> s;
  for (const std::uint32_t id : frame.id)
    if (id != kNoHit) s.insert(id);
  return {s.begin(), s.end()};
}

TEST(VisibleTriangles, AreTheSortedDistinctIdsOfTheFrame) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    Frame f;
    f.width = 37;
    f.height = 11;
    f.id.resize(f.pixel_count());
    const std::uint32_t span = trial % 5 == 0 ? 4'000'000u : 200u;  // bitmaps small and large
    for (std::uint32_t& id : f.id) id = rng() % 4 == 0 ? kNoHit : static_cast<std::uint32_t>(rng() % span);
    if (trial % 7 == 0) f.id[0] = kNoHit - 1;  // the largest id there is
    ASSERT_EQ(visible_triangles(f), ids_by_set(f)) << "trial " << trial;
  }
  Frame empty;
  EXPECT_TRUE(visible_triangles(empty).empty());
}

TEST(RunView, RecordsTheFrameAndTheDifferencesOfOtherMethods) {
  SurveyPlan plan;
  plan.sphere_views = 3;
  plan.width = 80;
  plan.height = 60;
  plan.methods = {Method::ZBuffer, Method::RayCast};
  plan.check = true;
  bind_plan_to_scene(plan, default_renderer().scene(), 0);
  const ViewSet views(plan);
  for (std::uint64_t i = 0; i < views.size(); ++i) {
    const ViewSpec v = views.view(i);
    const ViewRecord r = run_view(default_renderer(), plan, v);
    ASSERT_FALSE(r.failed()) << r.error;
    RenderOptions options;
    options.color = false;
    const Frame z = default_renderer().render(v.camera, Method::ZBuffer, options).frame;
    const Frame ray = default_renderer().render(v.camera, Method::RayCast, options).frame;
    const std::vector<std::uint32_t> zs = ids_by_set(z), rs = ids_by_set(ray);
    EXPECT_EQ(r.methods[0].ids, zs);
    EXPECT_EQ(r.methods[0].covered_pixels, covered_pixels(z));
    std::vector<std::uint32_t> only_ray, only_z;
    std::set_difference(rs.begin(), rs.end(), zs.begin(), zs.end(), std::back_inserter(only_ray));
    std::set_difference(zs.begin(), zs.end(), rs.begin(), rs.end(), std::back_inserter(only_z));
    EXPECT_EQ(r.methods[1].only_here, only_ray.size());
    EXPECT_EQ(r.methods[1].only_first, only_z.size());
    EXPECT_TRUE(r.methods[1].ids.empty());  // only the first method keeps its ids
    // The ray caster against itself agrees everywhere.
    EXPECT_EQ(r.methods[1].check->agree, std::uint64_t{80} * 60);
    EXPECT_EQ(r.methods[0].check->error, 0u);
  }
}

TEST(RunView, ACameraTheEngineRefusesIsAnErrorRecord) {
  SurveyPlan plan;
  plan.sphere_views = 1;
  bind_plan_to_scene(plan, default_renderer().scene(), 0);
  ViewSpec v = ViewSet(plan).view(0);
  v.camera.far = v.camera.near / 2;  // far before near
  const ViewRecord r = run_view(default_renderer(), plan, v);
  EXPECT_TRUE(r.failed());
  EXPECT_NE(r.error.find("camera"), std::string::npos) << r.error;
  EXPECT_TRUE(r.methods.empty());
}

}  // namespace
}  // namespace sightline::survey
