// What the commands share: loading the scene and choosing the camera.
#pragma once

#include <optional>
#include <string>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>

namespace sightline::app {

struct ChosenCamera {
  Camera camera;
  std::string name;  // file path, scene camera name, or "auto"
};

// The camera for a view. `camera_arg` is a camera JSON file, or the name of a camera in the scene;
// when empty, the scene's first camera, or else an automatic framing of the scene bounds.
// width/height override the image size. Throws Error naming the camera file on bad values.
ChosenCamera choose_camera(const Scene& scene, const std::string& camera_arg, std::optional<int> width,
                           std::optional<int> height);

}  // namespace sightline::app
