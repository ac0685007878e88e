// Exact visible area per triangle (bsp/visible_area.hpp) at 640 x 480 on a ~100k-triangle scan
// (nefertiti, 99,938 triangles, manifest camera "overview") and on a generated 100k sphere, with
// and without the solid angles, beside exact coverage of the same view (the same sweep with a
// colour splat). BSP build not timed. Issue 33's goal: 0.5 s on two cores.
//
// Beside them, visible_faces over many views of the scan (views on a Fibonacci sphere, as `sightline
// check --views`), exact against sampled (the z-buffer), through the public API as a user calls it.
//
// Run: build/bench/visible_area_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//      build/bench/visible_area_bench --benchmark_filter=Survey   (1,000 views each, once)
// (set SIGHTLINE_SHARED_MESHES, or keep ../shared/meshes next to the checkout, for the scan).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include <sightline/renderer.hpp>
#include <sightline/visibility.hpp>

#include "bench/bench_scenes.hpp"
#include "check/check_views.hpp"
#include "bsp/build_tree.hpp"
#include "bsp/exact_coverage.hpp"
#include "bsp/visible_area.hpp"
#include "mesh/generated_scenes.hpp"

namespace sightline::bench {
namespace {

struct Fixture {
  BenchScene view;
  bsp::Tree tree;
};

// "nefertiti" (shared scan) or "sphere_100k" (generated), at 640 x 480, built once; null when absent.
const Fixture* fixture(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[name];
  if (!slot) {
    auto f = std::make_unique<Fixture>();
    if (name == "sphere_100k") {
      f->view = {name, make_sphere_scene(100000), generated_scene_camera(640, 480)};
    } else {
      if (testing::shared_meshes_dir().empty()) return nullptr;
      f->view = shared_mesh("objects/nefertiti.ply", "overview", 640, 480);
    }
    f->tree = bsp::build_tree(f->view.scene, {});
    slot = std::move(f);
  }
  return slot.get();
}

void report(benchmark::State& state, const Fixture& f, const ExactCoverageStats& s) {
  state.counters["triangles"] = double(f.view.scene.triangles.size());
  state.counters["fragments"] = double(s.fragments);
  state.counters["pixel_visits"] = double(s.pixel_visits);
  state.counters["visible_parts"] = double(s.visible_parts);
}

void BM_VisibleArea(benchmark::State& state, const std::string& name, bool solid_angle) {
  const Fixture* f = fixture(name);
  if (!f) return state.SkipWithError("../shared/meshes not found");
  ExactCoverageStats stats;
  bsp::VisibleAreas result;
  for (auto _ : state) {
    result = bsp::compute_visible_areas(f->view.scene, f->tree, f->view.camera, {CullMode::Auto, solid_angle}, &stats);
    benchmark::DoNotOptimize(result);
  }
  report(state, *f, stats);
  state.counters["visible_triangles"] = double(result.triangles.size());
  state.counters["error_bound_px2"] = result.error_bound_px2;
}

void BM_ExactCoverageSameView(benchmark::State& state, const std::string& name) {
  const Fixture* f = fixture(name);
  if (!f) return state.SkipWithError("../shared/meshes not found");
  ExactCoverageStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(bsp::render_exact_coverage(f->view.scene, f->tree, f->view.camera, {}, &stats));
  report(state, *f, stats);
}

// visible_faces over `views` views of the scan, exact or sampled; the BSP tree and BVH are built
// before the clock starts.
void BM_Survey(benchmark::State& state, FaceMode mode) {
  const Fixture* f = fixture("nefertiti");
  if (!f) return state.SkipWithError("../shared/meshes not found");
  const Renderer renderer(f->view.scene);
  const std::vector<Camera> cameras = check::sphere_views(f->view.scene.bounds, static_cast<int>(state.range(0)), 640, 480);
  FaceVisibilityOptions options;
  options.mode = mode;
  renderer.prepare(mode == FaceMode::Exact ? Method::Bsp : Method::ZBuffer);
  FaceVisibility result;
  for (auto _ : state) result = visible_faces(renderer, cameras, options);
  std::uint64_t seen = 0, pairs = 0;
  for (const std::uint32_t n : result.views_seeing) seen += n > 0, pairs += n;
  state.counters["views"] = double(cameras.size());
  state.counters["triangles_seen"] = double(seen);
  state.counters["view_triangle_pairs"] = double(pairs);
  state.counters["s_per_view"] = benchmark::Counter(double(cameras.size()), benchmark::Counter::kIsIterationInvariantRate |
                                                                                benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(BM_Survey, exact, FaceMode::Exact)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Survey, sampled, FaceMode::Sampled)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

BENCHMARK_CAPTURE(BM_VisibleArea, nefertiti, std::string("nefertiti"), true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_VisibleArea, nefertiti_area_only, std::string("nefertiti"), false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ExactCoverageSameView, nefertiti, std::string("nefertiti"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_VisibleArea, sphere_100k, std::string("sphere_100k"), true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ExactCoverageSameView, sphere_100k, std::string("sphere_100k"))->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
