// Scenes for benchmarks: the real meshes of ../shared/meshes with their suggested cameras,
// loaded once per process.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "mesh/camera_fit.hpp"
#include <sightline/scene.hpp>
#include "tests/support/shared_manifest.hpp"

namespace sightline::bench {

struct BenchScene {
  std::string name;
  Scene scene;
  Camera camera;
};

// Loads a shared mesh by manifest id and completes its preferred camera at width x height.
// Returns nullptr when the shared meshes are absent.
inline const BenchScene* shared_bench_scene(const std::string& id, int width, int height) {
  static std::map<std::string, std::unique_ptr<BenchScene>> cache;
  const std::string key = id + "@" + std::to_string(width) + "x" + std::to_string(height);
  if (auto it = cache.find(key); it != cache.end()) return it->second.get();
  static const std::vector<testing::SharedMesh> meshes = testing::shared_meshes();
  const testing::SharedMesh* mesh = testing::find_shared_mesh(meshes, id);
  if (!mesh) return nullptr;
  auto s = std::make_unique<BenchScene>();
  s->name = id;
  s->scene = load_scene(mesh->file);
  s->camera = resolve_camera(testing::preferred_camera(*mesh), s->scene.bounds, id, width, height);
  return cache.emplace(key, std::move(s)).first->second.get();
}

}  // namespace sightline::bench
