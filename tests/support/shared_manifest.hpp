// The real meshes in ../shared/meshes: their manifest entries and suggested cameras, for tests and
// benchmarks. Empty when the folder is absent.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <sightline/camera.hpp>
#include "tests/support/shared_paths.hpp"

namespace sightline::testing {

struct SharedMesh {
  std::string id;                        // e.g. "stanford_bunny"
  std::filesystem::path file;            // absolute
  std::string category;                  // objects, scenes, cad, defects
  std::size_t triangles = 0;
  bool closed = false;
  nlohmann::json stats;                  // the manifest's computed facts
  std::map<std::string, CameraSpec> cameras;  // suggested cameras (no size or clip planes)
};

inline std::vector<SharedMesh> shared_meshes() {
  std::vector<SharedMesh> meshes;
  const std::filesystem::path dir = shared_meshes_dir();
  if (dir.empty()) return meshes;
  std::ifstream in(dir / "manifest.json");
  if (!in) return meshes;
  const nlohmann::json manifest = nlohmann::json::parse(in);
  for (const nlohmann::json& entry : manifest) {
    SharedMesh m;
    m.id = entry.at("id").get<std::string>();
    m.file = dir / entry.at("file").get<std::string>();
    m.category = entry.at("category").get<std::string>();
    m.stats = entry.at("stats");
    m.triangles = m.stats.at("triangles").get<std::size_t>();
    m.closed = m.stats.at("closed").get<bool>();
    for (const auto& [name, c] : entry.at("cameras").items()) {
      CameraSpec spec;
      const auto v = [&](const char* key) {
        const auto& a = c.at(key);
        return glm::dvec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
      };
      spec.camera.eye = v("eye");
      spec.camera.target = v("target");
      spec.camera.up = v("up");
      spec.camera.fov_y_deg = c.at("fov_y_deg").get<double>();
      m.cameras.emplace(name, spec);
    }
    meshes.push_back(std::move(m));
  }
  return meshes;
}

inline const SharedMesh* find_shared_mesh(const std::vector<SharedMesh>& meshes, const std::string& id) {
  for (const SharedMesh& m : meshes)
    if (m.id == id) return &m;
  return nullptr;
}

// The realistic camera of a mesh: inside_spawn for levels, else the first suggested one.
inline CameraSpec preferred_camera(const SharedMesh& mesh) {
  const auto spawn = mesh.cameras.find("inside_spawn");
  return spawn != mesh.cameras.end() ? spawn->second : mesh.cameras.begin()->second;
}

}  // namespace sightline::testing
