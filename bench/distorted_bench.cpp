// Cameras with lens distortion: the z-buffer (irregular samples, raster/irregular_zbuffer.hpp)
// against the pinhole z-buffer of the same K and pose, and against the ray caster of the same
// lens, at 1920x1080, ids and depth, through Renderer (samples and clusters ready, as in a
// trajectory of one calibrated camera):
// and the check of that frame through each lens:
//   build/bench/distorted_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <map>
#include <memory>
#include <string>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "bench/bench_scenes.hpp"
#include "core/view_transform.hpp"

namespace sightline::bench {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

const BenchScene* scene_named(const std::string& id) { return default_or_shared_bench_scene(id, kWidth, kHeight); }

// The scene's camera as a calibrated one (fx != fy, principal point off centre), with `lens`.
Camera calibrated(const Camera& look_at, const std::optional<Distortion>& lens) {
  const ViewTransform v = make_view_transform(look_at);
  Camera c = look_at;
  c.pinhole = Pinhole{v.scale_x * 0.5 * kWidth * 1.02, v.scale_y * 0.5 * kHeight * 0.98, 0.5 * kWidth - 0.5 + 11.3,
                      0.5 * kHeight - 0.5 - 7.1, PixelCenters::Integer};
  c.distortion = lens;
  validate_camera(c, "bench camera");
  return c;
}

std::optional<Distortion> lens_named(const std::string& name) {
  Distortion d;
  if (name == "pinhole") return std::nullopt;
  if (name == "opencv") {
    d.k1 = -0.12;
    d.k2 = 0.02;
    d.p1 = 0.001;
    d.p2 = -0.0005;
  } else {
    d.model = Distortion::Model::Fisheye;
    d.k1 = 0.05;
    d.k2 = -0.01;
  }
  return d;
}

// One renderer per scene for every benchmark of this program (its lenses, clusters and BVH kept).
Renderer& renderer_of(const std::string& id, const Scene& scene) {
  static std::map<std::string, std::unique_ptr<Renderer>> renderers;
  std::unique_ptr<Renderer>& renderer = renderers[id];
  if (!renderer) renderer = std::make_unique<Renderer>(scene);
  return *renderer;
}

void frame(benchmark::State& state, const std::string& id, const std::string& lens, Method method) {
  const BenchScene* b = scene_named(id);
  if (!b) return state.SkipWithError("../shared/meshes not found");
  Renderer& renderer = renderer_of(id, b->scene);
  const Camera camera = calibrated(b->camera, lens_named(lens));
  RenderOptions options;
  options.color = false;
  RenderResult result;
  renderer.render(camera, method, options, result);  // the lens's samples, the clusters, the BVH
  for (auto _ : state) renderer.render(camera, method, options, result);
  state.counters["triangles"] = static_cast<double>(b->scene.triangles.size());
}

// The check of the z-buffer's frame (the certified reference, the frame, the classes), the lens's
// points and plane samples already made.
void check(benchmark::State& state, const std::string& id, const std::string& lens) {
  const BenchScene* b = scene_named(id);
  if (!b) return state.SkipWithError("../shared/meshes not found");
  const Checker checker(renderer_of(id, b->scene));
  const Camera camera = calibrated(b->camera, lens_named(lens));
  const std::vector<Method> methods{Method::ZBuffer};
  std::uint64_t errors = checker.check_view(id, camera, methods).error_pixels();
  for (auto _ : state) errors += checker.check_view(id, camera, methods).error_pixels();
  state.counters["error_pixels"] = static_cast<double>(errors);
}

const int kRegistered = [] {
  for (const char* id : {"default", "stanford_bunny", "nefertiti", "igea", "oa_dm1"})
    for (const auto& [lens, method] : std::vector<std::pair<std::string, Method>>{
             {"pinhole", Method::ZBuffer}, {"opencv", Method::ZBuffer}, {"fisheye", Method::ZBuffer}, {"opencv", Method::RayCast}})
      benchmark::RegisterBenchmark(("Distorted/" + std::string(id) + "/" + lens + "/" + std::string(method_name(method))).c_str(), frame, id, lens,
                                   method)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  for (const char* id : {"default", "nefertiti", "igea", "oa_dm1"})
    for (const char* lens : {"pinhole", "opencv", "fisheye"})
      benchmark::RegisterBenchmark(("DistortedCheck/" + std::string(id) + "/" + lens).c_str(), check, id, std::string(lens))
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  return 0;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
