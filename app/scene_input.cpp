#include "app/scene_input.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>

#include "mesh/camera_fit.hpp"
#include "mesh/camera_json.hpp"
#include <sightline/error.hpp>

namespace sightline::app {
namespace {

bool allow_outside_uris = false;

}  // namespace

Scene load_input_scene(const std::filesystem::path& path, std::uint64_t memory_budget_bytes) {
  return load_scene(path, SceneLoadOptions{.memory_budget_bytes = memory_budget_bytes,
                                           .allow_outside_uris = allow_outside_uris});
}

void add_scene_load_flags(CLI::App& command) {
  command.add_flag("--allow-outside-uris", allow_outside_uris,
                   "Read glTF buffer files outside the glTF's folder (refused by default)");
}

ChosenCamera choose_camera(const Scene& scene, const std::string& camera_arg, std::optional<int> width,
                           std::optional<int> height) {
  if (!camera_arg.empty()) {
    for (const NamedCamera& named : scene.cameras)
      if (named.name == camera_arg)
        return {resolve_camera(named.spec, scene.bounds, scene.source.string() + ": camera '" + named.name + "'",
                               width, height),
                named.name};
    if (!std::filesystem::exists(camera_arg))
      throw Error(ErrorKind::FileIo, camera_arg, "no such camera file, and the scene has no camera of that name");
    const CameraSpec spec = load_camera_file(camera_arg);
    return {resolve_camera(spec, scene.bounds, camera_arg, width, height), camera_arg};
  }
  if (!scene.cameras.empty()) {
    const NamedCamera& first = scene.cameras.front();
    return {resolve_camera(first.spec, scene.bounds, scene.source.string() + ": camera '" + first.name + "'", width,
                           height),
            first.name};
  }
  Camera camera = frame_bounds(scene.bounds, width.value_or(1024), height.value_or(768));
  validate_camera(camera, "automatic camera");
  return {camera, "auto"};
}

}  // namespace sightline::app
