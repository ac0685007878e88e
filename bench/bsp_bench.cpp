// BSP benchmarks: exact build time on the bunny, igea and a generated million-triangle scene
// (throughput, fragment ratio, depth, predicates and exact fallbacks side by side), the same build
// in plain double arithmetic (what exactness costs, and the painter's error pixels with each
// tree), the sweep over K candidates, back-to-front traversal per view, and the painter.
//
// Run: build/bench/bsp_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (set SIGHTLINE_SHARED_MESHES, or keep ../shared/meshes next to the checkout, for the real meshes).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "check/check_views.hpp"
#include "tests/support/shared_paths.hpp"
#include "bench/bsp_generated_scene.hpp"
#include "bsp/build_baseline.hpp"
#include "bsp/build_tree.hpp"
#include "bsp/render_painter.hpp"
#include "bsp/traversal.hpp"
#include "mesh/generated_scenes.hpp"
#include <sightline/scene.hpp>

namespace sightline::bench {
namespace {

namespace fs = std::filesystem;

// Scenes by name, loaded once: "bunny", "igea", "oa_sago2" (shared meshes), "torus_field_1m" or
// "sphere_<n>k" (generated).
const Scene* bench_scene(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<Scene>> scenes;
  const std::lock_guard lock(mutex);
  auto& slot = scenes[name];
  if (!slot) {
    if (name == "torus_field_1m") {
      slot = std::make_unique<Scene>(torus_field());
    } else if (name.starts_with("sphere_")) {  // sphere_<n>k: a UV sphere of about n thousand triangles
      slot = std::make_unique<Scene>(make_sphere_scene(std::stoul(name.substr(7)) * 1000));
    } else {
      const fs::path root = testing::shared_meshes_dir();
      const std::map<std::string, std::string> files{{"bunny", "objects/stanford_bunny.ply"}, {"igea", "objects/igea.ply"},
                                                     {"oa_sago2", "scenes/oa_sago2.ply"}};
      if (root.empty() || !files.count(name)) return nullptr;
      slot = std::make_unique<Scene>(load_scene(root / files.at(name)));
    }
  }
  return slot.get();
}

// Trees by (scene, K, arithmetic), built once for the traversal and painter benchmarks.
const bsp::Tree* bench_tree(const std::string& name, std::uint32_t k = 5) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<bsp::Tree>> trees;
  const Scene* scene = bench_scene(name);
  if (!scene) return nullptr;
  const std::lock_guard lock(mutex);
  auto& slot = trees[name + "/" + std::to_string(k)];
  if (!slot) {
    bsp::BuildOptions options;
    options.parameters.candidates = k;
    slot = std::make_unique<bsp::Tree>(bsp::build_tree(*scene, options));
  }
  return slot.get();
}

// Error pixels of the painter with this tree against the ray caster, over three sphere views.
std::uint64_t painter_error_pixels(const Scene& scene, const bsp::Tree& tree) {
  const Renderer renderer(scene);
  const Checker checker(renderer);
  std::uint64_t errors = 0;
  for (const Camera& camera : check::sphere_views(scene.bounds, 3, 480, 360))
    errors += checker.compare(camera, bsp::render_painter(scene, tree, camera, {}), kDefaultSubpixelBits, nullptr, 0).stats.all().error;
  return errors;
}

void report_tree(benchmark::State& state, const Scene& scene, const bsp::Tree& tree) {
  const BspBuildStats& s = tree.stats;
  state.counters["triangles"] = double(scene.triangles.size());
  state.counters["ktri_per_s"] = benchmark::Counter(double(scene.triangles.size()) * 1e-3, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["fragment_ratio"] = s.fragment_ratio();
  state.counters["nodes"] = double(s.nodes);
  state.counters["max_depth"] = double(s.max_depth);
  state.counters["mean_depth"] = s.mean_depth;
  state.counters["splits"] = double(s.splits);
  state.counters["predicates"] = double(s.predicates.calls);
  state.counters["exact_fallbacks"] = double(s.predicates.exact);
  state.counters["exact_percent"] = s.predicates.calls ? 100.0 * double(s.predicates.exact) / double(s.predicates.calls) : 0.0;
  state.counters["threads"] = double(s.threads);
}

void build_exact(benchmark::State& state, const std::string& name, std::uint32_t k, bool peel) {
  const Scene* scene = bench_scene(name);
  if (!scene) return state.SkipWithError("../shared/meshes not found");
  bsp::BuildOptions options;
  options.parameters.candidates = k;
  options.peel_convex = peel;
  std::unique_ptr<bsp::Tree> tree;
  for (auto _ : state) tree = std::make_unique<bsp::Tree>(bsp::build_tree(*scene, options));
  report_tree(state, *scene, *tree);
  if (name != "torus_field_1m" && name != "sphere_64k" && k == 5) state.counters["painter_error_px"] = double(painter_error_pixels(*scene, *tree));
}

void build_plain_double(benchmark::State& state, const std::string& name) {
  const Scene* scene = bench_scene(name);
  if (!scene) return state.SkipWithError("../shared/meshes not found");
  std::uint64_t lost = 0;
  std::unique_ptr<bsp::Tree> tree;
  for (auto _ : state) tree = std::make_unique<bsp::Tree>(bsp::build_tree_plain_double(*scene, {}, &lost));
  report_tree(state, *scene, *tree);
  state.counters["lost_fragments"] = double(lost);
  if (name != "torus_field_1m") state.counters["painter_error_px"] = double(painter_error_pixels(*scene, *tree));
}

// Back to front from sphere views around the scene (all of it in view), frustum culling on.
void traverse(benchmark::State& state, const std::string& name, bool frustum) {
  const Scene* scene = bench_scene(name);
  const bsp::Tree* tree = bench_tree(name);
  if (!scene || !tree) return state.SkipWithError("../shared/meshes not found");
  const std::vector<Camera> cameras = check::sphere_views(scene->bounds, 8, 1920, 1080);
  std::vector<bsp::ViewFrustum> frusta;
  for (const Camera& c : cameras) frusta.push_back(bsp::make_view_frustum(c));
  std::size_t view = 0;
  TraversalStats stats;
  std::uint64_t checksum = 0;
  for (auto _ : state) {
    const std::size_t v = view++ % cameras.size();
    bsp::visit_fragments(*tree, cameras[v].eye, bsp::VisitOrder::BackToFront, frustum ? &frusta[v] : nullptr,
                         [&](std::uint32_t f) { checksum += f; }, stats);
  }
  benchmark::DoNotOptimize(checksum);
  const double views = double(state.iterations());
  state.counters["fragments"] = double(tree->fragments.size());
  state.counters["nodes_per_view"] = double(stats.nodes_visited) / views;
  state.counters["culled_per_view"] = double(stats.subtrees_culled) / views;
  state.counters["Mfragments_per_s"] = benchmark::Counter(double(stats.fragments_visited) * 1e-6, benchmark::Counter::kIsRate);
  state.counters["exact_eye_tests"] = double(stats.predicates.exact);
}

void paint(benchmark::State& state, const std::string& name) {
  const Scene* scene = bench_scene(name);
  const bsp::Tree* tree = bench_tree(name);
  if (!scene || !tree) return state.SkipWithError("../shared/meshes not found");
  const Camera camera = check::sphere_views(scene->bounds, 1, 1920, 1080)[0];
  PainterStats stats;
  Frame frame;
  for (auto _ : state) frame = bsp::render_painter(*scene, *tree, camera, {}, &stats);
  state.counters["draw_ms"] = stats.draw_ms;
  state.counters["triangles_drawn"] = double(stats.primitives.rasterized);
  state.counters["pixels_written"] = double(stats.pixels_written);
  const Renderer renderer(*scene);
  state.counters["error_px"] = double(Checker(renderer).compare(camera, frame, kDefaultSubpixelBits, nullptr, 0).stats.all().error);
}

const int kRegistered = [] {
  benchmark::RegisterBenchmark("BuildExact/torus_field_1m", build_exact, "torus_field_1m", 5u, true)
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
  for (const char* name : {"bunny", "igea", "torus_field_1m"})
    benchmark::RegisterBenchmark((std::string("BuildPlainDouble/") + name).c_str(), build_plain_double, name)
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
  // Convex sets with and without peeling (the plain auto-partition is quadratic there: the 64k
  // sphere took 183 s; only the smaller ones are run without).
  for (const char* name : {"sphere_4k", "sphere_16k", "sphere_64k", "bunny", "igea"})
    benchmark::RegisterBenchmark((std::string("BuildExact/") + name).c_str(), build_exact, name, 5u, true)
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
  for (const char* name : {"sphere_4k", "sphere_16k", "bunny", "igea"})
    benchmark::RegisterBenchmark((std::string("BuildExactNoPeel/") + name).c_str(), build_exact, name, 5u, false)
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
  for (const std::uint32_t k : {1u, 2u, 3u, 5u, 8u, 12u, 16u, 24u})
    benchmark::RegisterBenchmark(("CandidateSweep/bunny/K" + std::to_string(k)).c_str(), build_exact, "bunny", k, true)
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
  for (const char* name : {"bunny", "igea", "torus_field_1m"}) {
    benchmark::RegisterBenchmark((std::string("TraverseBackToFront/") + name).c_str(), traverse, name, true)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark((std::string("TraverseBackToFront/") + name + "/no_frustum").c_str(), traverse, name, false)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
  }
  for (const char* name : {"bunny", "oa_sago2"})
    benchmark::RegisterBenchmark((std::string("Painter1080p/") + name).c_str(), paint, name)->Unit(benchmark::kMillisecond)->UseRealTime();
  return 0;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
