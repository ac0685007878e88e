// Building scenes in code for tests: the library's scene builder, plus shorthands.
#pragma once

#include <string>
#include <vector>

#include "mesh/scene_builder.hpp"

namespace sightline::testing {

using sightline::append_box;
using sightline::append_mesh;

inline Scene scene_from_triangles(const std::vector<glm::dvec3>& vertices, const std::vector<Triangle>& triangles) {
  Scene scene;
  scene.source = "test-scene";
  append_mesh(scene, vertices, triangles);
  return scene;
}

}  // namespace sightline::testing
