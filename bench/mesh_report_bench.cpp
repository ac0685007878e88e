// What the mesh report costs at load: analyze_mesh whole, and find_self_intersection alone (the
// exact test that lets back-face culling be automatic), on shared solids and generated spheres.
//
// Run: build/bench/mesh_report_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (set SIGHTLINE_SHARED_MESHES, or keep ../shared/meshes next to the checkout, for the shared ones).
#include <benchmark/benchmark.h>

#include <string>

#include "bench/bench_scenes.hpp"
#include "mesh/generated_scenes.hpp"
#include "mesh/mesh_report.hpp"
#include "mesh/self_intersection.hpp"

namespace sightline::bench {
namespace {

// A shared mesh by manifest id, or "sphere_<triangles>" generated; null when absent.
const Scene* scene_of(const std::string& name) {
  static std::map<std::string, Scene> cache;
  if (auto it = cache.find(name); it != cache.end()) return &it->second;
  if (name.rfind("sphere_", 0) == 0) return &cache.emplace(name, make_sphere_scene(std::stoul(name.substr(7)))).first->second;
  const BenchScene* shared = shared_bench_scene(name, 64, 64);
  return shared ? &cache.emplace(name, shared->scene).first->second : nullptr;
}

void BM_AnalyzeMesh(benchmark::State& state, const std::string& name) {
  const Scene* scene = scene_of(name);
  if (!scene) return state.SkipWithError("shared meshes not found");
  for (auto _ : state) benchmark::DoNotOptimize(analyze_mesh(scene->vertices, scene->triangles));
  state.counters["triangles"] = double(scene->triangles.size());
}

void BM_SelfIntersection(benchmark::State& state, const std::string& name) {
  const Scene* scene = scene_of(name);
  if (!scene) return state.SkipWithError("shared meshes not found");
  SelfIntersection answer = SelfIntersection::NotTested;
  for (auto _ : state) benchmark::DoNotOptimize(answer = find_self_intersection(scene->vertices, scene->triangles));
  state.counters["found"] = answer == SelfIntersection::Found;
  state.counters["undecided"] = answer == SelfIntersection::Undecided;
}

const bool registered = [] {
  for (const std::string name : {"nefertiti", "igea", "armadillo", "horse", "trimesh_counter", "sphere_100000", "sphere_1000000"}) {
    benchmark::RegisterBenchmark(("analyze_mesh/" + name).c_str(), BM_AnalyzeMesh, name)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("self_intersection/" + name).c_str(), BM_SelfIntersection, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return true;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
