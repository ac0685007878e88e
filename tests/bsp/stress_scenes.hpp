// Small scenes that stress exactness: near-coplanar triangles, shared vertices and edges, slivers,
// vertices exactly on other triangles' planes, and all of it again far from the origin.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mesh/generated_scenes.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::testing {

// A mesh of n x n quads over [0, 1]^2 at height z(x, y), two triangles per quad: every interior
// edge shared by two triangles, every interior vertex by six.
inline void append_grid(Scene& scene, int n, double (*height)(double, double), const glm::dvec3& offset,
                        const std::string& name) {
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      v.push_back(offset + glm::dvec3(x, y, height(x, y)));
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  append_mesh(scene, v, t, name);
}

// Near-coplanar: a flat grid and copies lifted and tilted by 1e-12 .. 1e-6, crossing each other.
inline Scene near_coplanar_scene() {
  Scene scene;
  scene.source = "near-coplanar";
  append_grid(scene, 3, [](double, double) { return 0.0; }, glm::dvec3(0.0), "flat");
  append_grid(scene, 3, [](double x, double) { return 1e-12 * (x - 0.5); }, glm::dvec3(0.1, 0.05, 0.0), "tilt12");
  append_grid(scene, 2, [](double x, double y) { return 1e-9 * (x - y); }, glm::dvec3(-0.2, 0.1, 0.0), "tilt9");
  append_grid(scene, 2, [](double, double y) { return 1e-6 * (0.3 - y); }, glm::dvec3(0.3, -0.1, 0.0), "tilt6");
  return scene;
}

// Shared vertices and edges: a bumpy closed-looking surface and a box, meshes touching along edges.
inline Scene shared_edges_scene() {
  Scene scene;
  scene.source = "shared-edges";
  append_grid(scene, 4, [](double x, double y) { return 0.2 * std::sin(6.0 * x) * std::cos(5.0 * y); }, glm::dvec3(0.0),
              "bumps");
  append_box(scene, {0.2, 0.2, -0.3}, {0.7, 0.6, 0.25}, "box");
  append_box(scene, {0.7, 0.2, -0.3}, {0.9, 0.6, 0.1}, "neighbour");  // shares a face plane with the box
  return scene;
}

// Slivers: needle triangles through a coarse grid and through each other.
inline Scene sliver_scene() {
  Scene scene;
  scene.source = "slivers";
  append_grid(scene, 2, [](double x, double y) { return 0.3 * x * y; }, glm::dvec3(0.0), "base");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (std::uint32_t i = 0; i < 14; ++i) {
    const glm::dvec3 a{u(rng), u(rng), u(rng) - 0.5}, b{u(rng), u(rng), u(rng) - 0.5};
    const glm::dvec3 c = a + (b - a) * 0.37 + glm::dvec3(1e-7 * (i + 1), -2e-7, 3e-7);
    v.insert(v.end(), {a, b, c});
    t.push_back({3 * i, 3 * i + 1, 3 * i + 2});
  }
  append_mesh(scene, v, t, "needles");
  return scene;
}

// Points exactly on planes: axis-aligned triangles on x = 0, y = 0, z = 0 and triangles whose
// vertices lie exactly on those planes (and on each other's edges) without sharing indices.
inline Scene on_plane_scene() {
  Scene scene;
  scene.source = "on-plane";
  const std::vector<glm::dvec3> v{{0, 0, 0},   {1, 0, 0},  {0, 1, 0},   {0, 0, 1},    {-1, 0.5, 0}, {0.5, -1, 0},
                                  {0, 0.5, -1}, {0.5, 0, 0.5}, {0.25, 0.25, 0}, {0, 0.25, 0.25}, {0.75, 0.25, -0.5},
                                  {-0.5, -0.5, 0.5}};
  const std::vector<Triangle> t{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {4, 5, 6}, {7, 8, 9}, {1, 10, 11}, {8, 10, 3}, {9, 4, 11}};
  append_mesh(scene, v, t, "axis");
  // Coincident opposite copies (back to back) and an exact duplicate.
  append_mesh(scene, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 2, 1}}, "flipped");
  append_mesh(scene, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, "duplicate");
  return scene;
}

// The scene moved by `offset` (each vertex rounded to the nearest double there).
inline Scene translated(const Scene& in, const glm::dvec3& offset) {
  Scene out;
  out.source = in.source.string() + "-translated";
  for (const SceneMesh& m : in.meshes) {
    std::vector<glm::dvec3> v;
    for (std::uint32_t i = 0; i < m.vertex_count; ++i) v.push_back(in.vertices[m.first_vertex + i] + offset);
    std::vector<Triangle> t;
    for (std::uint32_t i = 0; i < m.triangle_count; ++i) {
      Triangle tri = in.triangles[m.first_triangle + i];
      for (auto& index : tri) index -= m.first_vertex;
      t.push_back(tri);
    }
    append_mesh(out, v, t, m.name, m.color, m.opacity);
  }
  return out;
}

// The whole stress set, each scene also translated to 1e6 from the origin.
inline std::vector<Scene> stress_scenes() {
  std::vector<Scene> scenes{near_coplanar_scene(), shared_edges_scene(), sliver_scene(), on_plane_scene(),
                            random_soup(11, 24)};
  const std::size_t n = scenes.size();
  for (std::size_t i = 0; i < n; ++i) scenes.push_back(translated(scenes[i], glm::dvec3(1e6, -1e6, 1e6)));
  return scenes;
}

// The one mesh of `in` with its vertices moved by `move` (and the winding reversed when asked).
inline Scene reshaped(const Scene& in, const std::string& name, glm::dvec3 (*move)(const glm::dvec3&), bool reverse) {
  std::vector<glm::dvec3> v;
  for (const glm::dvec3& p : in.vertices) v.push_back(move(p));
  std::vector<Triangle> t = in.triangles;
  if (reverse)
    for (Triangle& tri : t) std::swap(tri[1], tri[2]);
  Scene out;
  out.source = name;
  append_mesh(out, v, t, name);
  return out;
}

// Convex and nearly convex sets, where auto-partition planes stop dividing: a sphere seen from
// outside, the same inside out (a room), one with flat caps (coplanar hull faces whose inner
// vertices are not hull vertices), one with a dent and a smaller sphere inside, and the sphere
// again far from the origin.
inline std::vector<Scene> convex_scenes() {
  const Scene sphere = make_uv_sphere(12, 24);
  const auto same = [](const glm::dvec3& p) { return p; };
  Scene dented = reshaped(sphere, "dented-sphere", [](const glm::dvec3& p) {
    return p.x > 0.8 ? glm::dvec3(0.6 * p.x, p.y, p.z) : p;
  }, false);
  const Scene inner = make_uv_sphere(6, 12);
  std::vector<Triangle> t = inner.triangles;
  std::vector<glm::dvec3> v;
  for (const glm::dvec3& p : inner.vertices) v.push_back(0.3 * p + glm::dvec3(-0.2, 0.1, 0.0));
  append_mesh(dented, v, t, "inner");
  return {reshaped(sphere, "sphere", same, false), reshaped(sphere, "inside-out-sphere", same, true),
          reshaped(sphere, "capped-sphere", [](const glm::dvec3& p) {
            return glm::dvec3(p.x, std::clamp(p.y, -0.75, 0.75), p.z);
          }, false),
          dented, translated(reshaped(sphere, "far-sphere", same, false), glm::dvec3(1e6, -1e6, 1e6))};
}

}  // namespace sightline::testing
