// A batch of views rendered by Renderer::render(cameras) (views in parallel, each frame on the
// same threads) against the loop a program writes without it: one render after another into one
// RenderResult. Same frames (checked before timing: mismatched_views); views per second.
//   build/bench/batch_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <optional>
#include <cstring>
#include <numbers>
#include <span>
#include <vector>

#include <sightline/renderer.hpp>

#include "bench/bench_scenes.hpp"

namespace sightline::bench {
namespace {

constexpr int kViews = 64;

// kViews cameras on a ring around the scene, looking at its centre.
std::vector<Camera> ring_of_cameras(const Scene& scene, int width, int height) {
  const glm::dvec3 centre = 0.5 * (scene.bounds.min + scene.bounds.max);
  const double radius = 1.3 * scene.bounds.diagonal();
  std::vector<Camera> cameras;
  for (int i = 0; i < kViews; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kViews;
    const glm::dvec3 eye = centre + radius * glm::dvec3(std::cos(a), 0.35, std::sin(a));
    cameras.push_back(look_at(eye, centre, width, height, 0.02 * radius, 4.0 * radius));
  }
  return cameras;
}

struct BatchScene {
  std::unique_ptr<Renderer> renderer;
  std::vector<Camera> cameras;
};

const BatchScene* batch_scene(const std::string& id, int width, int height) {
  static std::map<std::string, std::unique_ptr<BatchScene>> made;
  const std::string key = id + "/" + std::to_string(width) + "x" + std::to_string(height);
  if (auto it = made.find(key); it != made.end()) return it->second.get();
  std::optional<Scene> scene;
  if (id == "default") {
    scene = load_scene(std::filesystem::path(SIGHTLINE_SOURCE_DIR) / "data/default/scene.json");
  } else {
    const BenchScene* shared = shared_bench_scene(id, width, height);
    if (!shared) return nullptr;
    scene = shared->scene;
  }
  auto b = std::make_unique<BatchScene>();
  b->cameras = ring_of_cameras(*scene, width, height);
  b->renderer = std::make_unique<Renderer>(std::move(*scene));
  b->renderer->prepare(Method::ZBuffer);
  return (made[key] = std::move(b)).get();
}

bool same_frame(const Frame& a, const Frame& b) {
  return a.id == b.id && std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

// mode 0: a loop of single renders into one result (each frame overwrites the last: the least
// memory traffic, but only the last frame is kept); mode 2: the same loop into one result per
// view, kept (the frames a batch gives); mode 1: the batch into results kept across iterations.
// All reuse their buffers, as a program rendering many batches would.
void views(benchmark::State& state, const std::string& id, int width, int height) {
  const BatchScene* b = batch_scene(id, width, height);
  if (!b) return state.SkipWithError("../shared/meshes not found");
  const int mode = static_cast<int>(state.range(0));
  const bool batch = mode == 1;
  RenderOptions options;
  options.color = false;  // ids and depth: what a visibility survey reads
  std::vector<RenderResult> results;
  b->renderer->render(b->cameras, Method::ZBuffer, options, results);
  RenderResult one;
  int mismatched = 0;
  for (std::size_t i = 0; i < b->cameras.size(); ++i) {
    b->renderer->render(b->cameras[i], Method::ZBuffer, options, one);
    mismatched += same_frame(one.frame, results[i].frame) ? 0 : 1;
  }
  for (auto _ : state) {
    if (batch) {
      b->renderer->render(b->cameras, Method::ZBuffer, options, results);
      benchmark::DoNotOptimize(results.data());
    } else if (mode == 2) {
      for (std::size_t i = 0; i < b->cameras.size(); ++i) b->renderer->render(b->cameras[i], Method::ZBuffer, options, results[i]);
      benchmark::DoNotOptimize(results.data());
    } else {
      for (const Camera& camera : b->cameras) {
        b->renderer->render(camera, Method::ZBuffer, options, one);
        benchmark::DoNotOptimize(one.frame.id.data());
      }
    }
  }
  state.counters["views_per_s"] = benchmark::Counter(double(kViews) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["mismatched_views"] = mismatched;
  state.SetLabel(batch ? "batch" : mode == 2 ? "loop, a result per view" : "loop, one result");
}

const bool registered = [] {
  for (const char* id : {"default", "nefertiti", "stanford_bunny"})
    for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1920, 1080}})
      benchmark::RegisterBenchmark(fmt::format("batch_views/{}/{}x{}", id, w, h).c_str(),
                                   [id = std::string(id), w = w, h = h](benchmark::State& s) { views(s, id, w, h); })
          ->ArgName("mode")
          ->Arg(0)
          ->Arg(2)
          ->Arg(1)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  return true;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
