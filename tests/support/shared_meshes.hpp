// The real meshes in ../shared/meshes and the cameras their manifest.json suggests, for tests and
// benchmarks. Header-only; needs nlohmann_json.
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/camera_json.hpp"
#include <sightline/error.hpp>

namespace sightline::testing {

struct SharedMeshView {
  std::string file;         // relative to the meshes folder, e.g. "objects/stanford_bunny.ply"
  std::string camera_name;  // "overview", "inside_spawn", ...
  CameraSpec spec;          // eye, target, up, fov; size and clip planes left to resolve_camera
  std::size_t triangles = 0;
};

// Every (mesh, suggested camera) pair of dir/manifest.json, in manifest order. Throws Error(FileIo,
// ...) when the manifest is missing, Error(FileFormat, ...) when it is malformed.
inline std::vector<SharedMeshView> shared_mesh_views(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "manifest.json";
  std::ifstream in(path);
  if (!in) throw Error(ErrorKind::FileIo, path.string(), "cannot open");
  const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
  if (!manifest.is_array()) throw Error(ErrorKind::FileFormat, path.string(), "expected a JSON array of meshes");
  std::vector<SharedMeshView> views;
  for (const nlohmann::json& mesh : manifest) {
    const std::string file = mesh.value("file", "");
    const std::size_t triangles = mesh.contains("stats") ? mesh["stats"].value("triangles", std::size_t{0}) : 0;
    if (!mesh.contains("cameras")) continue;
    for (const auto& [name, camera] : mesh["cameras"].items()) {
      nlohmann::json fields;  // the camera proper, without notes
      for (const char* key : {"eye", "target", "up", "fov_y_deg"})
        if (camera.contains(key)) fields[key] = camera[key];
      views.push_back({file, name, parse_camera_json(fields.dump(), path.string() + ": " + file + " camera " + name),
                       triangles});
    }
  }
  return views;
}

}  // namespace sightline::testing
