// Peer: Embree packet ray casting of the benchmark scenes, one primary ray per pixel centre.
// The time reported is the caster's trace stage (ids and depths of every pixel written into the
// frame): the equivalent of the z-buffer's id + depth frame, without the frame allocation and the
// colour shading that RayCaster::render also does.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "bench/bench_accuracy.hpp"
#include "bench/bench_registry.hpp"
#include "bench/peers/peers.hpp"
#include "raycast/ray_caster.hpp"

namespace sightline::bench {
namespace {

void BM_EmbreePackets(benchmark::State& state, const std::string& key) {
  const BenchScene* b = scene_or_skip(state, key);
  if (!b) return;
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  const raycast::RayCaster caster(b->scene);  // BVH build is not timed
  RayCastStats stats;
  Frame frame = caster.render(b->camera);
  for (auto _ : state) {
    frame = caster.render(b->camera, &stats);
    benchmark::DoNotOptimize(frame.id.data());
    state.SetIterationTime(stats.trace_ms * 1e-3);
  }
  const double pixels = static_cast<double>(frame.pixel_count());
  state.counters["triangles"] = static_cast<double>(b->scene.triangles.size());
  state.counters["mrays_per_s"] = benchmark::Counter(pixels * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["id_mismatch_vs_zbuffer"] = static_cast<double>(id_mismatches(frame, fast_frame(*b)));
  state.counters["bvh_build_ms"] = caster.build_ms();
  state.counters["peak_rss_mb"] = peak_rss_mb();
  state.SetLabel(b->name);
}

}  // namespace

void register_embree_benchmarks() {
  for (const std::string& key : comparison_scene_keys())
    for (int threads : {1, 2})
      benchmark::RegisterBenchmark(("embree_packets/" + key).c_str(), BM_EmbreePackets, key)
          ->Arg(threads)
          ->ArgName("threads")
          ->Unit(benchmark::kMillisecond)
          ->UseManualTime();
  // Beside the z-buffer's scaling_triangles and scaling_clusters rows.
  for (const std::string& key : scaling_scene_keys())
    benchmark::RegisterBenchmark(("scaling_embree/" + key).c_str(), BM_EmbreePackets, key)
        ->Arg(2)
        ->ArgName("threads")
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
}

}  // namespace sightline::bench
