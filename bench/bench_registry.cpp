#include "bench/bench_registry.hpp"

#include <functional>
#include <map>
#include <memory>
#include <mutex>

namespace sightline::bench {
namespace {

using Factory = std::function<BenchScene()>;

const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> f{
      {"sphere_1.3M", [] { return sphere_scene(1'300'000); }},
      {"sphere_10k", [] { return sphere_scene(10'000); }},
      {"sphere_100k", [] { return sphere_scene(100'000); }},
      {"sphere_1M", [] { return sphere_scene(1'000'000); }},
      {"sphere_4M", [] { return sphere_scene(4'000'000); }},
      {"sphere_10M", [] { return sphere_scene(10'000'000); }},
      {"sphere_16M", [] { return sphere_scene(16'000'000); }},
      {"soup_100k", [] { return overlapping_soup(100'000); }},
      {"subpixel_grid_1M", [] { return subpixel_grid(707, 600); }},
      {"small_16px_1M", [] { return small_triangles(1'000'000, 16.0); }},
      {"small_32px_500k", [] { return small_triangles(500'000, 32.0); }},
      {"large_back_to_front_200", [] { return large_triangles(200, true); }},
      {"large_front_to_back_200", [] { return large_triangles(200, false); }},
      {"city_49k", [] { return occluder_city(64); }},
      {"city_4M", [] { return dense_city(64, 9); }},
      {"bunny", [] { return shared_mesh("objects/stanford_bunny.ply", "overview"); }},
      {"igea", [] { return shared_mesh("objects/igea.ply", "overview"); }},
      {"armadillo", [] { return shared_mesh("objects/armadillo.ply", "overview"); }},
      {"nefertiti", [] { return shared_mesh("objects/nefertiti.ply", "overview"); }},
      {"q3_20kdm2", [] { return shared_mesh("scenes/q3_20kdm2.ply", "inside_spawn"); }},
      {"oa_sago2", [] { return shared_mesh("scenes/oa_sago2.ply", "inside_spawn"); }},
      {"oa_ctf_inyard", [] { return shared_mesh("scenes/oa_ctf_inyard.ply", "inside_spawn"); }},
      {"oa_dm1", [] { return shared_mesh("scenes/oa_dm1.ply", "inside_spawn"); }},
  };
  return f;
}

}  // namespace

const std::vector<std::string>& comparison_scene_keys() {
  static const std::vector<std::string> keys{"sphere_1.3M", "soup_100k", "subpixel_grid_1M", "city_49k", "city_4M",
                                             "bunny",       "igea",      "armadillo",        "q3_20kdm2",
                                             "oa_sago2",    "oa_ctf_inyard", "oa_dm1"};
  return keys;
}

const std::vector<std::string>& scaling_scene_keys() {
  static const std::vector<std::string> keys{"sphere_10k", "sphere_100k", "sphere_1M", "sphere_4M", "sphere_16M"};
  return keys;
}

const std::vector<std::string>& throughput_scene_keys() {
  static const std::vector<std::string> keys{"large_back_to_front_200", "large_front_to_back_200", "small_16px_1M",
                                             "small_32px_500k"};
  return keys;
}

const BenchScene& bench_scene(const std::string& key) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<BenchScene>> cache;
  const std::lock_guard lock(mutex);
  auto it = cache.find(key);
  if (it == cache.end()) {
    const auto f = factories().find(key);
    if (f == factories().end()) throw Error(ErrorKind::InvalidArgument, key, "no such benchmark scene");
    it = cache.emplace(key, std::make_unique<BenchScene>(f->second())).first;
  }
  return *it->second;
}

const BenchScene* scene_or_skip(benchmark::State& state, const std::string& key) {
  try {
    return &bench_scene(key);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) throw;
    state.SkipWithError(e.what());
    return nullptr;
  }
}

}  // namespace sightline::bench
