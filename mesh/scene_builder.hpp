// Building scenes in code (generated test, stress and benchmark scenes): meshes appended in
// order with global ids, world-space vertices, bounds and the full mesh report.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <sightline/scene.hpp>

namespace sightline {

// Appends a mesh given in world space (indices local to `vertices`); returns its first primitive
// id. Throws Error(InvalidArgument, name, ...) when the scene would exceed kMaxTrianglesPerScene
// or an index is out of range.
std::uint32_t append_mesh(Scene& scene, const std::vector<glm::dvec3>& vertices, const std::vector<Triangle>& triangles,
                          const std::string& name = "mesh", glm::vec3 color = {0.8f, 0.8f, 0.8f}, float opacity = 1.0f);

// Appends a closed axis-aligned box [lo, hi]: 12 triangles wound counter-clockwise from outside.
std::uint32_t append_box(Scene& scene, glm::dvec3 lo, glm::dvec3 hi, const std::string& name = "box",
                         glm::vec3 color = {0.8f, 0.8f, 0.8f});

}  // namespace sightline
