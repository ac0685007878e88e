// What the commands share: loading the scene and choosing the camera.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>

namespace CLI {
class App;
}

namespace sightline::app {

// The scene a command reads, with the flags every scene-reading command shares
// (--allow-outside-uris); throws what load_scene throws.
Scene load_input_scene(const std::filesystem::path& path, std::uint64_t memory_budget_bytes = 0);

// Adds the shared scene flags to a command that reads a scene (one process runs one command, so
// they set process-wide options).
void add_scene_load_flags(CLI::App& command);

struct ChosenCamera {
  Camera camera;
  std::string name;  // file path, scene camera name, or "auto"
};

// The camera for a view. `camera_arg` is a camera file (any read_camera_file reads: Sightline
// camera JSON, a COLMAP model, transforms.json, Open3D JSON), or the name of a camera in the
// scene; when empty, the scene's first camera, or else an automatic framing of the scene bounds.
// A file holding several cameras needs `camera_name` to pick one. width/height override the image
// size (a calibrated K is scaled to it). Clip planes the file lacks are fitted to the scene.
// Throws Error naming the camera file on bad values (FileIo when there is neither such a file nor
// such a scene camera; InvalidArgument for a missing or absent camera_name).
ChosenCamera choose_camera(const Scene& scene, const std::string& camera_arg, const std::string& camera_name,
                           std::optional<int> width, std::optional<int> height);

// Every camera for the views of a check: all of a camera file's cameras (or the one called
// camera_name), else what choose_camera gives.
std::vector<ChosenCamera> choose_cameras(const Scene& scene, const std::string& camera_arg, const std::string& camera_name,
                                         std::optional<int> width, std::optional<int> height);

}  // namespace sightline::app
