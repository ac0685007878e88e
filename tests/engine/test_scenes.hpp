// Scenes and cameras the engine tests share: the default scene of data/ and its cameras.
#pragma once

#include <sightline/camera.hpp>
#include <sightline/error.hpp>
#include <sightline/scene.hpp>

#include "mesh/camera_fit.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::testing {

inline const Scene& default_scene() {
  static const Scene scene = load_scene(data_dir() / "default" / "scene.json");
  return scene;
}

// The default scene's camera `name` at width x height.
inline Camera default_camera(const std::string& name, int width = 160, int height = 90) {
  const Scene& scene = default_scene();
  for (const NamedCamera& c : scene.cameras)
    if (c.name == name) return resolve_camera(c.spec, scene.bounds, name, width, height);
  throw Error(ErrorKind::InvalidArgument, name, "no such camera in the default scene");
}

}  // namespace sightline::testing
