// Z-buffer benchmarks: the fast path's id + depth frame (colours resolved separately) and the
// scalar reference, with throughput and error counters side by side; the peers in bench/peers/
// render the same scenes in the same run (Embree packet ray casting, Mesa llvmpipe), so
// bench/ratio_table.py can turn one JSON output into ratios.
//
// Counters: mtri_per_s (scene triangles / s), gpx_tested_per_s (covered samples depth-tested /
// s), mismatch_vs_reference (pixels whose id or depth bits differ from the reference path: must
// be 0), error_vs_embree (pixels the exact classifier of `sightline check` calls errors against
// the ray caster: must be 0), binning_bytes_per_tri (set-up records, bins and tile counts per
// set-up triangle), frame_buffers_mb (the id + depth frame), peak_rss_mb (process).
#include <benchmark/benchmark.h>
#include <numeric>
#include <tbb/global_control.h>

#include "bench/bench_accuracy.hpp"
#include "bench/bench_registry.hpp"
#include "bench/peers/peers.hpp"
#include "core/clock.hpp"
#include "raster/clusters.hpp"
#include "raster/render_zbuffer.hpp"
#include "core/shading.hpp"
#include "raster/zbuffer_renderer.hpp"

namespace sightline::bench {
namespace {

// The fast path's id + depth frame of `camera`, buffers reused from frame to frame, on
// state.range(0) threads.
void run_fast(benchmark::State& state, const BenchScene& b, const Camera& camera, bool check_accuracy,
              const raster::ClusterSet* clusters = nullptr, raster::OcclusionMode occlusion = raster::OcclusionMode::Auto) {
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  raster::ZBufferRenderer renderer;
  raster::ZBufferOptions options;
  options.resolve_colors = false;
  options.clusters = clusters;
  options.occlusion = occlusion;
  Frame frame;
  ZBufferStats s;
  renderer.render(b.scene, camera, options, frame, &s);  // warm the buffers
  double transform_ms = 0, setup_ms = 0, raster_ms = 0, cluster_test_ms = 0, occlusion_ms = 0;
  for (auto _ : state) {
    renderer.render(b.scene, camera, options, frame, &s);
    benchmark::DoNotOptimize(frame.id.data());
    transform_ms += s.transform_ms;
    cluster_test_ms += s.clusters.test_ms;
    occlusion_ms += s.clusters.occlusion_ms;
    setup_ms += s.transform_ms + s.setup_ms;
    raster_ms += s.raster_ms;
  }
  const auto iterations = static_cast<double>(state.iterations());
  const auto triangles = static_cast<double>(b.scene.triangles.size());
  state.counters["triangles"] = triangles;
  state.counters["mtri_per_s"] = benchmark::Counter(triangles * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["gpx_tested_per_s"] =
      benchmark::Counter(static_cast<double>(s.pixels_tested) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["transform_ms"] = transform_ms / iterations;  // vertices (and the cluster test)
  state.counters["setup_ms"] = setup_ms / iterations;        // transform, set-up and binning
  state.counters["raster_ms"] = raster_ms / iterations;
  state.counters["binning_bytes_per_tri"] =
      static_cast<double>(s.binning.binning_bytes) / std::max(1.0, static_cast<double>(s.binning.setup_triangles));
  state.counters["setup_triangles"] = static_cast<double>(s.binning.setup_triangles);
  state.counters["point_triangles"] = static_cast<double>(s.binning.point_triangles);
  state.counters["no_sample_triangles"] = static_cast<double>(s.binning.no_sample_triangles);
  state.counters["frame_buffers_mb"] = static_cast<double>(frame.pixel_count() * 8) / (1 << 20);
  state.counters["peak_rss_mb"] = peak_rss_mb();
  if (check_accuracy) {
    raster::ZBufferOptions reference;
    reference.path = RasterPath::Reference;
    state.counters["mismatch_vs_reference"] =
        static_cast<double>(id_depth_mismatches(frame, raster::render_zbuffer(b.scene, camera, reference)));
    state.counters["error_vs_embree"] = static_cast<double>(errors_vs_raycast(b, camera, frame));
  }
  if (clusters) {
    state.counters["clusters"] = static_cast<double>(s.clusters.clusters);
    state.counters["clusters_frustum_culled"] = static_cast<double>(s.clusters.frustum_culled);
    state.counters["clusters_backface_culled"] = static_cast<double>(s.clusters.backface_culled);
    state.counters["cluster_test_ms"] = cluster_test_ms / iterations;
    state.counters["occluders"] = static_cast<double>(s.clusters.occluders);
    state.counters["clusters_occluded"] = static_cast<double>(s.clusters.occlusion_culled);
    state.counters["occluded_triangles"] = static_cast<double>(s.clusters.occluded_triangles);
    state.counters["hidden_estimate"] = s.clusters.hidden_estimate;
    state.counters["occlusion_ms"] = occlusion_ms / iterations;  // the occluders' pass and the test
  }
  state.SetLabel(b.name + " " + s.binning.isa + " " + std::to_string(camera.width) + "x" + std::to_string(camera.height));
}

void BM_ZBufferFast(benchmark::State& state, const std::string& key) {
  if (const BenchScene* b = scene_or_skip(state, key)) run_fast(state, *b, b->camera, true);
}

// The same with the scene's clusters (raster/clusters.hpp), built once before the frames:
// cluster_build_ms is that build (compare with the ray caster's bvh_build_ms).
void run_clusters(benchmark::State& state, const std::string& key, raster::OcclusionMode occlusion) {
  const BenchScene* b = scene_or_skip(state, key);
  if (!b) return;
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  const auto start = StageClock::now();
  const raster::ClusterSet clusters = raster::build_clusters(b->scene);
  const double build_ms = elapsed_ms(start);
  run_fast(state, *b, b->camera, true, &clusters, occlusion);
  state.counters["cluster_build_ms"] = build_ms;
  state.counters["cluster_bytes_per_tri"] =
      static_cast<double>(clusters.bytes()) / std::max(1.0, static_cast<double>(b->scene.triangles.size()));
}

void BM_ZBufferClusters(benchmark::State& state, const std::string& key) { run_clusters(state, key, raster::OcclusionMode::Auto); }

// Clusters with the occlusion test (raster/occlusion.hpp) off (range 1 = 0) or always run (2),
// to see what it saves or costs where Auto would or would not run it.
void BM_ZBufferClustersOcclusion(benchmark::State& state, const std::string& key) {
  run_clusters(state, key, state.range(1) == 0 ? raster::OcclusionMode::Off : raster::OcclusionMode::Always);
}

// Resolution scaling: the scene's camera at width x height (range 1, 2).
void BM_ZBufferResolution(benchmark::State& state, const std::string& key) {
  const BenchScene* b = scene_or_skip(state, key);
  if (!b) return;
  Camera camera = b->camera;
  camera.width = static_cast<int>(state.range(1));
  camera.height = static_cast<int>(state.range(2));
  run_fast(state, *b, camera, false);
}

// The scalar reference: the whole call (it always shades); id_depth_ms is its own transform +
// raster stage time, the figure to compare with the fast path's frame.
void BM_ZBufferReference(benchmark::State& state, const std::string& key) {
  const BenchScene* b = scene_or_skip(state, key);
  if (!b) return;
  raster::ZBufferOptions options;
  options.path = RasterPath::Reference;
  ZBufferStats s;
  double id_depth_ms = 0;
  for (auto _ : state) {
    const Frame frame = raster::render_zbuffer(b->scene, b->camera, options, &s);
    benchmark::DoNotOptimize(frame.id.data());
    id_depth_ms += s.transform_ms + s.raster_ms;
  }
  state.counters["id_depth_ms"] = id_depth_ms / static_cast<double>(state.iterations());
  state.counters["triangles"] = static_cast<double>(b->scene.triangles.size());
  state.SetLabel(b->name);
}

// Colour resolve of the fast path's frame: the reference's serial loop, or the parallel cached one.
void BM_ColorResolve(benchmark::State& state, const std::string& key) {
  const BenchScene* b = scene_or_skip(state, key);
  if (!b) return;
  Frame frame = fast_frame(*b);
  const bool parallel = state.range(0) != 0;
  for (auto _ : state) {
    if (parallel)
      resolve_colors_parallel(b->scene, b->camera, frame);
    else
      resolve_colors(b->scene, b->camera, frame);
    benchmark::DoNotOptimize(frame.color.data());
  }
  Frame serial = frame;
  resolve_colors(b->scene, b->camera, serial);
  state.counters["color_mismatch_vs_serial"] = static_cast<double>(
      std::inner_product(frame.color.begin(), frame.color.end(), serial.color.begin(), std::size_t{0}, std::plus<>(),
                         [](const glm::vec3& x, const glm::vec3& y) { return x == y ? std::size_t{0} : std::size_t{1}; }));
  state.SetLabel(b->name + (parallel ? " parallel" : " serial"));
}

// The scene's view as a look-at camera (model 0), as the same view through a calibrated K and
// world-to-camera (1: the cost of the calibrated path alone), and through a K with fx != fy and
// the principal point 5% off centre (2).
void BM_CameraModel(benchmark::State& state, const std::string& key) {
  const BenchScene* b = scene_or_skip(state, key);
  if (!b) return;
  const Camera& look_at = b->camera;
  CameraIntrinsics in = intrinsics_of(look_at, PixelCenters::Half);
  if (state.range(1) == 2) {
    in.k[0][0] *= 1.03;
    in.k[1][1] *= 0.98;
    in.k[2][0] += 0.05 * look_at.width;
    in.k[2][1] -= 0.05 * look_at.height;
  }
  const Camera camera =
      state.range(1) == 0 ? look_at : camera_from_intrinsics(in, look_at.width, look_at.height, look_at.near, look_at.far);
  run_fast(state, *b, camera, true);
}

template <class F>
void add(const std::string& name, F&& f, const std::string& key) {
  benchmark::RegisterBenchmark(name.c_str(), f, key)->Unit(benchmark::kMillisecond)->UseRealTime();
}

void register_zbuffer_benchmarks() {
  for (const std::string& key : comparison_scene_keys()) {
    benchmark::RegisterBenchmark(("zbuffer_fast/" + key).c_str(), BM_ZBufferFast, key)
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    add("zbuffer_reference/" + key, BM_ZBufferReference, key);
  }
  for (const std::string& key : throughput_scene_keys())
    benchmark::RegisterBenchmark(("zbuffer_fast/" + key).c_str(), BM_ZBufferFast, key)
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  for (const std::string& key : scaling_scene_keys()) {
    benchmark::RegisterBenchmark(("scaling_triangles/" + key).c_str(), BM_ZBufferFast, key)
        ->ArgName("threads")
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("scaling_clusters/" + key).c_str(), BM_ZBufferClusters, key)
        ->ArgName("threads")
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (const std::string& key : comparison_scene_keys()) {
    benchmark::RegisterBenchmark(("zbuffer_clusters/" + key).c_str(), BM_ZBufferClusters, key)
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("zbuffer_clusters_occlusion/" + key).c_str(), BM_ZBufferClustersOcclusion, key)
        ->ArgNames({"threads", "mode"})
        ->Args({2, 0})
        ->Args({2, 2})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (const char* key : {"bunny", "nefertiti", "q3_20kdm2", "sphere_1.3M"})
    benchmark::RegisterBenchmark(("camera_model/" + std::string(key)).c_str(), BM_CameraModel, std::string(key))
        ->ArgNames({"threads", "model"})
        ->Args({2, 0})
        ->Args({2, 1})
        ->Args({2, 2})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  for (const char* key : {"bunny", "sphere_1.3M"})
    benchmark::RegisterBenchmark(("scaling_resolution/" + std::string(key)).c_str(), BM_ZBufferResolution, std::string(key))
        ->ArgNames({"threads", "w", "h"})
        ->Args({2, 640, 480})
        ->Args({2, 1280, 720})
        ->Args({2, 1920, 1080})
        ->Args({2, 2560, 1440})
        ->Args({2, 3840, 2160})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  for (const char* key : {"bunny", "nefertiti", "oa_sago2", "sphere_1.3M"})
    benchmark::RegisterBenchmark(("color_resolve/" + std::string(key)).c_str(), BM_ColorResolve, std::string(key))
        ->ArgName("parallel")
        ->Arg(0)
        ->Arg(1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

}  // namespace
}  // namespace sightline::bench

int main(int argc, char** argv) {
  sightline::bench::register_zbuffer_benchmarks();
  sightline::bench::register_embree_benchmarks();
  sightline::bench::register_llvmpipe_benchmarks();
  sightline::bench::register_plain_embree_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
