// Embree primary-ray throughput (Mrays/s) and BVH build time on the real meshes at 1920x1080,
// by packet size and coherence flag. Run: build/bench/raycast_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "bench/bench_scenes.hpp"
#include "raycast/ray_caster.hpp"

namespace sightline::bench {
namespace {

const char* const kMeshes[] = {"stanford_bunny", "armadillo", "nefertiti", "igea", "chinese_dragon", "oa_sago2",
                               "q3_20kdm2"};

struct Mode {
  const char* name;
  int packet;
  bool coherent;
};
const Mode kModes[] = {{"packet16_coherent", 16, true}, {"packet16_incoherent", 16, false}, {"packet8_coherent", 8, true},
                       {"packet4_coherent", 4, true},   {"single_ray", 1, true}};

void trace(benchmark::State& state, const std::string& mesh, Mode mode) {
  const BenchScene* s = shared_bench_scene(mesh, 1920, 1080);
  if (!s) {
    state.SkipWithError("../shared/meshes not found");
    return;
  }
  RayCastOptions options;
  options.packet_size = mode.packet;
  options.coherent = mode.coherent;
  const raycast::RayCaster caster(s->scene, options);
  RayCastStats stats;
  for (auto _ : state) {
    Frame f = caster.render(s->camera, &stats);
    benchmark::DoNotOptimize(f.id.data());
  }
  const double rays = double(s->camera.width) * s->camera.height;
  state.counters["Mrays_per_s"] = benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["trace_ms"] = stats.trace_ms;
  state.counters["build_ms"] = caster.build_ms();
  state.counters["triangles"] = double(s->scene.triangles.size());
  state.counters["hit_fraction"] = double(stats.hits) / rays;
}

void build(benchmark::State& state, const std::string& mesh, BvhQuality quality) {
  const BenchScene* s = shared_bench_scene(mesh, 1920, 1080);
  if (!s) {
    state.SkipWithError("../shared/meshes not found");
    return;
  }
  RayCastOptions options;
  options.quality = quality;
  for (auto _ : state) {
    const raycast::RayCaster caster(s->scene, options);
    benchmark::DoNotOptimize(caster.build_ms());
  }
  state.counters["Mtri_per_s"] =
      benchmark::Counter(double(s->scene.triangles.size()) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

const int kRegistered = [] {
  for (const char* mesh : kMeshes) {
    for (const Mode& mode : kModes)
      benchmark::RegisterBenchmark((std::string("RayCast/") + mesh + "/" + mode.name).c_str(), trace, mesh, mode)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    for (auto [name, q] : {std::pair{"low", BvhQuality::Low}, std::pair{"medium", BvhQuality::Medium},
                           std::pair{"high", BvhQuality::High}})
      benchmark::RegisterBenchmark((std::string("BvhBuild/") + mesh + "/" + name).c_str(), build, mesh, q)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  }
  return 0;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
