// What the commands share: loading the scene and choosing the camera.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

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

// The camera for a view. `camera_arg` is a camera JSON file, or the name of a camera in the scene;
// when empty, the scene's first camera, or else an automatic framing of the scene bounds.
// width/height override the image size. Throws Error naming the camera file on bad values
// (FileIo when there is neither such a file nor such a scene camera).
ChosenCamera choose_camera(const Scene& scene, const std::string& camera_arg, std::optional<int> width,
                           std::optional<int> height);

}  // namespace sightline::app
