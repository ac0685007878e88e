// Z-buffer benchmarks: the fast path (id + depth frame, colours resolved separately) against the
// scalar reference, with throughput and error counters side by side. The peers in bench/peers/
// render the same scenes in the same run (Embree packet ray casting, Mesa llvmpipe).
//
// Counters: mtri_per_s (scene triangles per second), gpx_tested_per_s (covered samples depth-
// tested per second), mismatch_vs_reference (pixels whose id or depth bits differ from the
// reference path: must be 0), error_vs_embree (pixels the exact classifier of `sightline check`
// calls errors against the ray caster: must be 0), binning_bytes_per_tri, peak_rss_mb.
#include <benchmark/benchmark.h>
#include <cstring>
#include <map>
#include <mutex>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include "app/check/frame_comparison.hpp"
#include "bench/bench_registry.hpp"
#include "raster/render_zbuffer.hpp"
#include "raster/shading.hpp"
#include "raster/zbuffer_renderer.hpp"
#include "raycast/ray_caster.hpp"

namespace sightline::bench {
namespace {

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

std::uint64_t id_depth_mismatches(const Frame& a, const Frame& b) {
  if (a.pixel_count() != b.pixel_count()) return std::max(a.pixel_count(), b.pixel_count());
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    n += a.id[i] != b.id[i] || std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)) != 0;
  return n;
}

// Error counters of the fast path on one scene, computed once per process.
struct Accuracy {
  std::uint64_t mismatch_vs_reference = 0;
  std::uint64_t error_vs_embree = 0;
};

const Accuracy& accuracy_of(const BenchScene& b) {
  static std::mutex mutex;
  static std::map<const BenchScene*, Accuracy> cache;
  const std::lock_guard lock(mutex);
  if (const auto it = cache.find(&b); it != cache.end()) return it->second;
  raster::ZBufferOptions options;
  const Frame fast = raster::render_zbuffer(b.scene, b.camera, options);
  options.path = raster::RasterPath::Reference;
  const Frame reference = raster::render_zbuffer(b.scene, b.camera, options);
  const raycast::RayCaster caster(b.scene);
  const Frame cast = caster.render(b.camera);
  const check::FrameComparison c =
      check::compare_frames(b.scene, b.camera, fast, cast, options.subpixel_bits, caster.local_origin(), 0);
  return cache[&b] = {id_depth_mismatches(fast, reference), c.stats.all().error};
}

void set_common_counters(benchmark::State& state, const BenchScene& b, const raster::ZBufferStats& s) {
  const auto triangles = static_cast<double>(b.scene.triangles.size());
  state.counters["triangles"] = triangles;
  state.counters["mtri_per_s"] = benchmark::Counter(triangles * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["gpx_tested_per_s"] =
      benchmark::Counter(static_cast<double>(s.pixels_tested) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_rss_mb"] = peak_rss_mb();
}

// The id + depth frame of the fast path, buffers reused from frame to frame. Args: threads.
void BM_ZBufferFast(benchmark::State& state, const std::string& key) {
  const BenchScene* b = nullptr;
  try {
    b = &bench_scene(key);
  } catch (const Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  const Accuracy& accuracy = accuracy_of(*b);
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  raster::ZBufferRenderer renderer;
  raster::ZBufferOptions options;
  options.resolve_colors = false;
  Frame frame;
  raster::ZBufferStats s;
  renderer.render(b->scene, b->camera, options, frame, &s);  // warm the buffers
  double setup_ms = 0, raster_ms = 0;
  for (auto _ : state) {
    renderer.render(b->scene, b->camera, options, frame, &s);
    benchmark::DoNotOptimize(frame.id.data());
    setup_ms += s.transform_ms + s.setup_ms;
    raster_ms += s.raster_ms;
  }
  set_common_counters(state, *b, s);
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["setup_ms"] = setup_ms / iterations;
  state.counters["raster_ms"] = raster_ms / iterations;
  state.counters["binning_bytes_per_tri"] =
      static_cast<double>(s.binning.binning_bytes) / std::max<double>(1.0, static_cast<double>(s.binning.setup_triangles));
  state.counters["mismatch_vs_reference"] = static_cast<double>(accuracy.mismatch_vs_reference);
  state.counters["error_vs_embree"] = static_cast<double>(accuracy.error_vs_embree);
  state.SetLabel(b->name + " " + s.binning.isa);
}

}  // namespace

void register_zbuffer_benchmarks() {
  for (const std::string& key : comparison_scene_keys())
    for (int threads : {1, 2})
      benchmark::RegisterBenchmark(("zbuffer_fast/" + key).c_str(), BM_ZBufferFast, key)
          ->Arg(threads)
          ->ArgName("threads")
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
}

}  // namespace sightline::bench

int main(int argc, char** argv) {
  sightline::bench::register_zbuffer_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
