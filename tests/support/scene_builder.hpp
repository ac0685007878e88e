// Building scenes in code for tests: meshes appended in order, ids global, reports computed.
#pragma once

#include <string>
#include <vector>

#include "mesh/mesh_report.hpp"
#include "mesh/scene.hpp"

namespace sightline::testing {

// Appends a mesh given in world space; returns its first primitive id.
inline std::uint32_t append_mesh(Scene& scene, const std::vector<glm::dvec3>& vertices,
                                 const std::vector<Triangle>& triangles, const std::string& name = "mesh",
                                 glm::vec3 color = {0.8f, 0.8f, 0.8f}, float opacity = 1.0f) {
  SceneMesh mesh;
  mesh.name = name;
  mesh.color = color;
  mesh.opacity = opacity;
  mesh.first_vertex = static_cast<std::uint32_t>(scene.vertices.size());
  mesh.vertex_count = static_cast<std::uint32_t>(vertices.size());
  mesh.first_triangle = static_cast<std::uint32_t>(scene.triangles.size());
  mesh.triangle_count = static_cast<std::uint32_t>(triangles.size());
  mesh.report = analyze_mesh(vertices, triangles);
  mesh.report.vertices = vertices.size();
  mesh.report.faces = mesh.report.triangles = triangles.size();
  mesh.report.max_face_degree = 3;
  mesh.report.format = "test";
  for (const glm::dvec3& v : vertices) mesh.bounds.extend(v);
  const auto mesh_index = static_cast<std::uint32_t>(scene.meshes.size());
  for (const Triangle& t : triangles) {
    scene.triangles.push_back({t[0] + mesh.first_vertex, t[1] + mesh.first_vertex, t[2] + mesh.first_vertex});
    scene.triangle_mesh.push_back(mesh_index);
  }
  scene.vertices.insert(scene.vertices.end(), vertices.begin(), vertices.end());
  scene.bounds.extend(mesh.bounds);
  scene.meshes.push_back(std::move(mesh));
  return scene.meshes.back().first_triangle;
}

inline Scene scene_from_triangles(const std::vector<glm::dvec3>& vertices, const std::vector<Triangle>& triangles) {
  Scene scene;
  scene.source = "test-scene";
  append_mesh(scene, vertices, triangles);
  return scene;
}

// A closed axis-aligned box [lo, hi], 12 triangles wound counter-clockwise seen from outside.
inline void append_box(Scene& scene, glm::dvec3 lo, glm::dvec3 hi, const std::string& name = "box") {
  std::vector<glm::dvec3> v;
  for (int i = 0; i < 8; ++i) v.push_back({(i & 4) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 1) ? hi.z : lo.z});
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  std::vector<Triangle> t;
  for (const auto& q : quads) {
    t.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    t.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  append_mesh(scene, v, t, name);
}

}  // namespace sightline::testing
