// The z-buffer's colour resolve against the floor it cannot beat: writing the frame's colour
// buffer (1920x1080 linear float RGB, 24.9 MB) with nothing read and nothing computed, on the
// same threads, into the same reused (already faulted-in) buffer. Also the whole frame with and
// without colour, which is what skipping colour saves when only ids and depth are wanted.
//   build/bench/resolve_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "bench/bench_scenes.hpp"
#include "core/shading.hpp"
#include "raster/zbuffer_renderer.hpp"

namespace sightline::bench {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

// Rows in blocks of 8, as the resolve splits them.
void fill_floor(benchmark::State& state) {
  std::vector<glm::vec3> color(static_cast<std::size_t>(kWidth) * kHeight, glm::vec3(0.0f));
  float value = 0.0f;
  for (auto _ : state) {
    value += 1.0f;
    const glm::vec3 c(value);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kHeight, 8), [&](const tbb::blocked_range<std::size_t>& r) {
      std::fill(color.begin() + static_cast<std::ptrdiff_t>(r.begin() * kWidth),
                color.begin() + static_cast<std::ptrdiff_t>(r.end() * kWidth), c);
    });
    benchmark::DoNotOptimize(color.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * color.size() * sizeof(glm::vec3)));
}

const BenchScene* scene_named(const std::string& id) { return default_or_shared_bench_scene(id, kWidth, kHeight); }

void resolve(benchmark::State& state, const std::string& id) {
  const BenchScene* b = scene_named(id);
  if (!b) return state.SkipWithError("../shared/meshes not found");
  raster::ZBufferOptions options;
  options.resolve_colors = false;
  Frame frame;
  raster::ZBufferRenderer().render(b->scene, b->camera, options, frame);
  frame.color.resize(frame.pixel_count());
  for (auto _ : state) {
    resolve_colors_parallel(b->scene, b->camera, frame);
    benchmark::DoNotOptimize(frame.color.data());
  }
  std::size_t covered = 0;
  for (const std::uint32_t i : frame.id) covered += i != kNoHit;
  state.counters["covered_percent"] = 100.0 * double(covered) / double(frame.pixel_count());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame.color.size() * sizeof(glm::vec3)));
}

void whole_frame(benchmark::State& state, const std::string& id, bool colors) {
  const BenchScene* b = scene_named(id);
  if (!b) return state.SkipWithError("../shared/meshes not found");
  raster::ZBufferRenderer renderer;
  Frame frame;
  raster::ZBufferOptions options;
  options.resolve_colors = colors;
  ZBufferStats stats;
  double resolve_ms = 0.0;
  for (auto _ : state) {
    renderer.render(b->scene, b->camera, options, frame, &stats);
    resolve_ms += stats.resolve_ms;
  }
  state.counters["resolve_ms"] = resolve_ms / double(state.iterations());
}

const int kRegistered = [] {
  benchmark::RegisterBenchmark("ColorWriteFloor/1920x1080", fill_floor)->Unit(benchmark::kMillisecond)->UseRealTime();
  for (const char* id : {"default", "nefertiti", "oa_sago2", "q3_20kdm2"}) {
    benchmark::RegisterBenchmark((std::string("Resolve/") + id).c_str(), resolve, id)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark((std::string("Frame/") + id + "/color").c_str(), whole_frame, id, true)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark((std::string("Frame/") + id + "/ids_and_depth").c_str(), whole_frame, id, false)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
  }
  return 0;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
