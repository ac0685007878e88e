// Run time against error of the z-buffer's sub-pixel precision: for each real mesh and
// S = 8, 12, 16 sub-pixel bits, the reference z-buffer frame time beside the per-pixel check
// against the Embree caster (edge, depth_tie and error pixels, depth difference) at 1920x1080.
// Run: build/bench/check_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "bench/bench_scenes.hpp"
#include "raster/render_zbuffer.hpp"

namespace sightline::bench {
namespace {

const char* const kMeshes[] = {"stanford_bunny", "armadillo", "igea",     "nefertiti", "horse", "elephant",
                               "fertility",      "spot",      "oa_sago2", "q3_20kdm2", "occt_cylinder_head",
                               "trimesh_counter"};

void zbuffer_against_raycast(benchmark::State& state, const std::string& mesh, int bits) {
  const BenchScene* s = shared_bench_scene(mesh, 1920, 1080);
  if (!s) {
    state.SkipWithError("../shared/meshes not found");
    return;
  }
  raster::ZBufferOptions options;
  options.subpixel_bits = bits;
  Frame frame;
  for (auto _ : state) {
    frame = raster::render_zbuffer_reference(s->scene, s->camera, options);
    benchmark::DoNotOptimize(frame.id.data());
  }
  // Accuracy, measured once outside the timed loop.
  const Renderer renderer(s->scene);
  const FrameComparison c = Checker(renderer).compare(s->camera, frame, bits);
  const ClassCounts all = c.stats.all();
  state.counters["covered_px"] = double(c.stats.covered_reference);
  state.counters["edge_px"] = double(all.edge);
  state.counters["depth_tie_px"] = double(all.depth_tie);
  state.counters["error_px"] = double(all.error);
  state.counters["edge_tie_pct"] = 100.0 * double(all.edge + all.depth_tie) / double(std::max<std::uint64_t>(1, c.stats.covered_reference));
  state.counters["depth_rel_max"] = c.stats.depth_rel_max;
}

const int kRegistered = [] {
  for (const char* mesh : kMeshes)
    for (int bits : {8, 12, 16})
      benchmark::RegisterBenchmark((std::string("ZBufferVsRayCast/") + mesh + "/bits" + std::to_string(bits)).c_str(),
                                   zbuffer_against_raycast, mesh, bits)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  return 0;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
