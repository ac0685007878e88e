#include "mesh/generated_scenes.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <random>

#include <sightline/error.hpp>

#include "mesh/scene_builder.hpp"

namespace sightline {

Scene make_uv_sphere(int rings, int segments) {
  if (rings < 3 || segments < 3)
    throw Error(ErrorKind::InvalidArgument, "uv sphere",
                fmt::format("needs at least 3 rings and 3 segments, got {} and {}", rings, segments));
  std::vector<glm::dvec3> v{{0, 1, 0}, {0, -1, 0}};
  for (int r = 1; r < rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * std::numbers::pi * s / segments;
      v.push_back({std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)});
    }
  }
  const auto ring = [&](int r, int s) { return static_cast<std::uint32_t>(2 + (r - 1) * segments + (s % segments)); };
  std::vector<Triangle> t;
  for (int s = 0; s < segments; ++s) {
    t.push_back({0, ring(1, s + 1), ring(1, s)});
    t.push_back({1, ring(rings - 1, s), ring(rings - 1, s + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      t.push_back({ring(r, s), ring(r, s + 1), ring(r + 1, s + 1)});
      t.push_back({ring(r, s), ring(r + 1, s + 1), ring(r + 1, s)});
    }
  }
  Scene scene;
  scene.source = fmt::format("generated sphere ({} triangles)", t.size());
  append_mesh(scene, v, t, "sphere");
  return scene;
}

Scene make_sphere_scene(std::size_t triangles) {
  // A UV sphere with n rings and 2n segments has 4 n (n - 1) triangles.
  const int rings = std::max(3, static_cast<int>(std::lround(std::sqrt(static_cast<double>(triangles) / 4.0))) + 1);
  return make_uv_sphere(rings, 2 * rings);
}

Scene make_soup_scene(std::size_t triangles, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  v.reserve(3 * triangles);
  t.reserve(triangles);
  for (std::size_t k = 0; k < triangles; ++k) {
    const glm::dvec3 centre{0.8 * u(rng), 0.8 * u(rng), 0.6 * u(rng)};
    const auto base = static_cast<std::uint32_t>(v.size());
    for (int j = 0; j < 3; ++j) v.push_back(centre + 0.25 * glm::dvec3(u(rng), u(rng), 0.5 * u(rng)));
    t.push_back({base, base + 1, base + 2});
  }
  Scene scene;
  scene.source = fmt::format("generated soup ({} triangles)", triangles);
  append_mesh(scene, v, t, "soup");
  return scene;
}

Camera generated_scene_camera(int width, int height) {
  Camera c;
  c.eye = {0.6, 0.5, 3.2};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  c.fov_y_deg = 40;
  c.width = width;
  c.height = height;
  c.near = 1.0;
  c.far = 6.0;
  return c;
}

}  // namespace sightline
