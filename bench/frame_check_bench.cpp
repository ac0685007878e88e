// Checking a frame made elsewhere (Checker::check_frame: the certified reference, then every pixel
// classified) against the ray caster's own frame from the same camera, 1920x1080, all threads: on
// a scan, a larger scan, a level, and a square drawn twice (every pixel an exact tie). The frame
// checked is the z-buffer's, ids and depth. Counters: what the certified reference decided
// exactly, what it corrected from Embree's answer, and the classes.
// Run: build/bench/frame_check_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "bench/bench_scenes.hpp"
#include "mesh/scene_builder.hpp"

namespace sightline::bench {
namespace {

// The square drawn twice, triangulated along both diagonals, filling most of the view.
BenchScene doubled_square(int width, int height) {
  BenchScene b{"doubled_square", {}, look_at({0.1, 0.05, 2.2}, {0, 0, 0}, width, height, 0.5, 10)};
  b.scene.source = "doubled-square";
  const std::vector<glm::dvec3> corners{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  append_mesh(b.scene, corners, {{0, 1, 2}, {0, 2, 3}}, "first");
  append_mesh(b.scene, corners, {{0, 1, 3}, {1, 2, 3}}, "second");
  return b;
}

const BenchScene* scene_named(const std::string& name) {
  static const BenchScene square = doubled_square(1920, 1080);
  if (name == "doubled_square") return &square;
  return shared_bench_scene(name, 1920, 1080);
}

ExternalFrame frame_of(const Renderer& renderer, const Camera& camera) {
  RenderOptions options;
  options.cull = CullMode::Off;
  const Frame f = renderer.render(camera, Method::ZBuffer, options).frame;
  return {f.width, f.height, std::vector<double>(f.depth.begin(), f.depth.end()), f.id};
}

void raycast_frame(benchmark::State& state, const std::string& name) {
  const BenchScene* s = scene_named(name);
  if (!s) return state.SkipWithError("../shared/meshes not found");
  const Renderer renderer(s->scene);
  renderer.render(s->camera, Method::RayCast);  // the BVH, built once
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(s->camera, Method::RayCast).frame.id.data());
}

void check_frame(benchmark::State& state, const std::string& name) {
  const BenchScene* s = scene_named(name);
  if (!s) return state.SkipWithError("../shared/meshes not found");
  const Renderer renderer(s->scene);
  const Checker checker(renderer);
  const ExternalFrame frame = frame_of(renderer, s->camera);
  FrameConvention convention;
  convention.subpixel_bits = kDefaultSubpixelBits;
  FrameCheck c = checker.check_frame(s->camera, frame, convention);  // both BVHs, built once
  for (auto _ : state) {
    c = checker.check_frame(s->camera, frame, convention);
    benchmark::DoNotOptimize(c.classes.data());
  }
  state.counters["decided_px"] = double(c.reference.decided);
  state.counters["near_edge_px"] = double(c.reference.near_edge);
  state.counters["near_tie_px"] = double(c.reference.near_tie);
  state.counters["corrected_px"] = double(c.reference.corrected);
  state.counters["trace_ms"] = c.reference.trace_ms;
  state.counters["certify_ms"] = c.reference.certify_ms;
  state.counters["edge_px"] = double(c.count(PixelClass::Edge));
  state.counters["depth_tie_px"] = double(c.count(PixelClass::DepthTie));
  state.counters["wrong_px"] = double(c.wrong_pixels());
}

const int kRegistered = [] {
  for (const char* name : {"stanford_bunny", "nefertiti", "igea", "q3_20kdm2", "doubled_square"}) {
    benchmark::RegisterBenchmark((std::string("RaycastFrame/") + name).c_str(), raycast_frame, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark((std::string("CheckFrame/") + name).c_str(), check_frame, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return 0;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
