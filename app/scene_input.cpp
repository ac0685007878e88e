#include "app/scene_input.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>

#include "mesh/camera_fit.hpp"
#include "mesh/camera_json.hpp"
#include <sightline/camera_files.hpp>
#include <algorithm>
#include <fmt/format.h>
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

namespace {

// The cameras of file `path` (one when `camera_name` is given), completed for the scene. A camera
// named after its file (a camera JSON) keeps the path as the view's name, as it always has; the
// cameras of a model (COLMAP's images, transforms.json's frames) keep their own names even when
// it holds one, so that --frames finds a frame by the image's name.
std::vector<ChosenCamera> file_cameras(const Scene& scene, const std::string& path, const std::string& camera_name,
                                       std::optional<int> width, std::optional<int> height) {
  const std::vector<NamedCamera> named = read_camera_file(path);
  std::vector<ChosenCamera> out;
  for (const NamedCamera& c : named) {
    if (!camera_name.empty() && c.name != camera_name) continue;
    const bool named_after_file = named.size() == 1 && c.name == std::filesystem::path(path).stem().string();
    const std::string subject = named_after_file ? path : fmt::format("{}: camera '{}'", path, c.name);
    out.push_back({resolve_camera(c.spec, scene.bounds, subject, width, height), named_after_file ? path : c.name});
  }
  if (out.empty()) {
    std::string names;
    for (std::size_t i = 0; i < named.size() && i < 5; ++i) names += (i ? ", " : "") + named[i].name;
    throw Error(ErrorKind::InvalidArgument, path,
                fmt::format("no camera named '{}' (the file holds {} cameras: {}{})", camera_name, named.size(), names,
                            named.size() > 5 ? ", ..." : ""));
  }
  return out;
}

}  // namespace

std::vector<ChosenCamera> choose_cameras(const Scene& scene, const std::string& camera_arg, const std::string& camera_name,
                                         std::optional<int> width, std::optional<int> height) {
  const bool scene_camera_named =
      std::any_of(scene.cameras.begin(), scene.cameras.end(), [&](const NamedCamera& c) { return c.name == camera_arg; });
  if (!camera_arg.empty() && !scene_camera_named && std::filesystem::exists(camera_arg))
    return file_cameras(scene, camera_arg, camera_name, width, height);
  return {choose_camera(scene, camera_arg, camera_name, width, height)};
}

ChosenCamera choose_camera(const Scene& scene, const std::string& camera_arg, const std::string& camera_name,
                           std::optional<int> width, std::optional<int> height) {
  if (!camera_arg.empty()) {
    for (const NamedCamera& named : scene.cameras)
      if (named.name == camera_arg) {
        if (!camera_name.empty())
          throw Error(ErrorKind::InvalidArgument, camera_arg, "--camera-name picks a camera of a camera file, not of the scene");
        return {resolve_camera(named.spec, scene.bounds, scene.source.string() + ": camera '" + named.name + "'",
                               width, height),
                named.name};
      }
    if (!std::filesystem::exists(camera_arg))
      throw Error(ErrorKind::FileIo, camera_arg, "no such camera file, and the scene has no camera of that name");
    std::vector<ChosenCamera> cameras = file_cameras(scene, camera_arg, camera_name, width, height);
    if (cameras.size() > 1)
      throw Error(ErrorKind::InvalidArgument, camera_arg,
                  fmt::format("the file holds {} cameras: choose one with --camera-name (the first is '{}')", cameras.size(),
                              cameras.front().name));
    return cameras.front();
  }
  if (!camera_name.empty())
    throw Error(ErrorKind::InvalidArgument, "--camera-name", "given without --camera FILE");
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
