// A generated BSP workload of about a million triangles: 250 tori of 4000 triangles each, placed
// and turned at random (fixed seed) in a box where many of them interpenetrate, so planes cut
// through other objects as in a cluttered scene, not only within one closed surface.
#pragma once

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "mesh/mesh_report.hpp"
#include <sightline/scene.hpp>

namespace sightline::bench {

inline Scene torus_field(int tori = 250, int rings = 50, int sides = 40, unsigned seed = 2024) {
  Scene scene;
  scene.source = "generated-torus-field-" + std::to_string(tori);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), angle(0.0, 2.0 * std::numbers::pi);
  const double extent = 2.2 * std::cbrt(static_cast<double>(tori));  // about one torus per 10 unit^3
  for (int k = 0; k < tori; ++k) {
    const glm::dmat4 transform = glm::rotate(glm::rotate(glm::translate(glm::dmat4(1.0), extent * glm::dvec3(unit(rng), unit(rng), unit(rng))),
                                                         angle(rng), glm::dvec3(1, 0, 0)),
                                             angle(rng), glm::dvec3(0, 1, 0));
    SceneMesh mesh;
    mesh.name = "torus" + std::to_string(k);
    mesh.first_vertex = static_cast<std::uint32_t>(scene.vertices.size());
    mesh.first_triangle = static_cast<std::uint32_t>(scene.triangles.size());
    std::vector<glm::dvec3> local;
    std::vector<Triangle> triangles;
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < sides; ++j) {
        const double u = 2.0 * std::numbers::pi * i / rings, v = 2.0 * std::numbers::pi * j / sides;
        const glm::dvec4 p = transform * glm::dvec4((1.0 + 0.35 * std::cos(v)) * std::cos(u), (1.0 + 0.35 * std::cos(v)) * std::sin(u),
                                                    0.35 * std::sin(v), 1.0);
        local.push_back(glm::dvec3(p));
      }
    const auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % rings) * sides + (j % sides)); };
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < sides; ++j) {
        triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    mesh.vertex_count = static_cast<std::uint32_t>(local.size());
    mesh.triangle_count = static_cast<std::uint32_t>(triangles.size());
    mesh.report = analyze_mesh(local, triangles);
    for (const glm::dvec3& p : local) mesh.bounds.extend(p);
    for (const Triangle& t : triangles) {
      scene.triangles.push_back({t[0] + mesh.first_vertex, t[1] + mesh.first_vertex, t[2] + mesh.first_vertex});
      scene.triangle_mesh.push_back(static_cast<std::uint32_t>(scene.meshes.size()));
    }
    scene.vertices.insert(scene.vertices.end(), local.begin(), local.end());
    scene.bounds.extend(mesh.bounds);
    scene.meshes.push_back(std::move(mesh));
  }
  return scene;
}

}  // namespace sightline::bench
