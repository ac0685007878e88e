// Anti-aliasing benchmarks on the default scene (320 x 180): exact area sampling per filter, and
// each supersampling pattern at 4, 16 and 64 samples per pixel with the box filter, with the
// error against exact coverage (RMSE, linear RGB) beside the throughput.
//
// Run: build/bench/aa_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "bsp/build_tree.hpp"
#include "bsp/exact_coverage.hpp"
#include "mesh/camera_fit.hpp"
#include <sightline/scene.hpp>
#include "raster/supersample.hpp"
#include "raycast/supersample_raycast.hpp"

namespace sightline::bench {
namespace {

struct AaFixture {
  Scene scene;
  Camera camera;
  bsp::Tree tree;
  std::unique_ptr<raycast::RayCaster> caster;
  std::vector<glm::dvec3> exact_box;
};

const AaFixture& fixture() {
  static const std::unique_ptr<AaFixture> f = [] {
    auto out = std::make_unique<AaFixture>();
    out->scene = load_scene(std::string(SIGHTLINE_SOURCE_DIR) + "/data/default/scene.json");
    out->camera = resolve_camera(out->scene.cameras.at(0).spec, out->scene.bounds, "main");
    out->camera.width = 320;
    out->camera.height = 180;
    out->tree = bsp::build_tree(out->scene, {});
    out->caster = std::make_unique<raycast::RayCaster>(out->scene);
    out->exact_box = bsp::render_exact_coverage(out->scene, out->tree, out->camera, {}).color;
    return out;
  }();
  return *f;
}

double rmse(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) sum += (a[i][c] - b[i][c]) * (a[i][c] - b[i][c]);
  return std::sqrt(sum / (3.0 * static_cast<double>(a.size())));
}

void BM_ExactCoverage(benchmark::State& state) {
  const AaFixture& f = fixture();
  const PixelFilter filter = default_filter(static_cast<FilterKind>(state.range(0)));
  ExactCoverageStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(bsp::render_exact_coverage(f.scene, f.tree, f.camera, {filter}, &stats));
  state.SetLabel(filter_name(filter.kind));
  state.counters["mpix_per_s"] = benchmark::Counter(double(f.camera.width) * f.camera.height * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["visible_parts"] = double(stats.visible_parts);
}
BENCHMARK(BM_ExactCoverage)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Supersample(benchmark::State& state) {
  const AaFixture& f = fixture();
  static const char* kPatterns[] = {"grid", "jitter", "random", "halton"};
  const SamplingSpec spec =
      parse_sampling(std::string(kPatterns[state.range(0)]) + ":" + std::to_string(state.range(1)));
  const PixelFilter box = default_filter(FilterKind::Box);
  LinearImage image;
  for (auto _ : state)
    image = pattern_is_shared(spec.pattern) ? raster::render_supersampled_zbuffer(f.scene, f.camera, spec, box)
                                                    : raycast::render_supersampled_raycast(f.scene, *f.caster, f.camera, spec, box);
  state.SetLabel(sampling_name(spec) + (pattern_is_shared(spec.pattern) ? " zbuffer" : " raycast"));
  state.counters["msamples_per_s"] = benchmark::Counter(double(f.camera.width) * f.camera.height * double(spec.samples) * 1e-6,
                                                        benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rmse"] = rmse(image.color, f.exact_box);
}
BENCHMARK(BM_Supersample)->ArgsProduct({{0, 1, 2, 3}, {4, 16, 64}})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sightline::bench
BENCHMARK_MAIN();
