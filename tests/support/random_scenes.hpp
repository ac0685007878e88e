// Random test scenes with fixed seeds: triangle soups with depth complexity, interpenetration,
// slivers, sub-pixel and huge triangles.
#pragma once

#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <random>
#include <string>

#include "tests/support/scene_builder.hpp"

namespace sightline::testing {

// `count` triangles as one open mesh: make(i, unit, size01) gives triangle i's three corners,
// drawn with unit() and size01(), seeded uniform draws on [-1, 1] and [0, 1].
template <class Make>
Scene seeded_soup(unsigned seed, int count, const std::string& source, const std::string& mesh, Make&& make) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit_draw(-1.0, 1.0), size_draw(0.0, 1.0);
  const auto unit = [&] { return unit_draw(rng); };
  const auto size01 = [&] { return size_draw(rng); };
  std::vector<glm::dvec3> vertices;
  std::vector<Triangle> triangles;
  for (int i = 0; i < count; ++i) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    for (const glm::dvec3& corner : make(i, unit, size01)) vertices.push_back(corner);
    triangles.push_back({base, base + 1, base + 2});
  }
  Scene scene;
  scene.source = source + "-" + std::to_string(seed);
  append_mesh(scene, vertices, triangles, mesh);
  return scene;
}

// `count` random triangles inside the box [-1, 1]^3 (sizes from tiny to the whole box, some
// slivers), as one open mesh. Interpenetration is everywhere.
inline Scene random_soup(unsigned seed, int count) {
  return seeded_soup(seed, count, "random-soup", "soup", [](int i, auto& unit, auto& size01) {
    const glm::dvec3 centre{unit(), unit(), unit()};
    const double scale = std::pow(10.0, -3.0 + 3.3 * size01());  // 1e-3 .. 2
    glm::dvec3 a{unit(), unit(), unit()}, b{unit(), unit(), unit()};
    glm::dvec3 c{unit(), unit(), unit()};
    if (i % 7 == 0) c = a + (b - a) * size01() + 1e-4 * c;  // a sliver
    return std::array<glm::dvec3, 3>{centre + scale * a, centre + scale * b, centre + scale * c};
  });
}

// `count` triangles much larger than the view: vertices up to `reach` from the origin in every
// direction, so most cross the near plane, leave the guard band or cover the whole screen. Seen
// from random_camera they exercise clipping, the int64 edge tiers and the huge-triangle paths.
inline Scene huge_triangle_soup(unsigned seed, int count, double reach = 1e4) {
  return seeded_soup(seed, count, "huge-soup", "huge", [reach](int, auto& unit, auto& size01) {
    const glm::dvec3 centre{unit(), unit(), unit()};
    const double scale = std::pow(reach, size01());  // 1 .. reach
    std::array<glm::dvec3, 3> corners;
    for (glm::dvec3& corner : corners) corner = centre + scale * glm::dvec3{unit(), unit(), unit()};
    return corners;
  });
}

// An n x n grid of quads (2 n^2 triangles, shared vertices, random diagonals) over [-1, 1]^2 in
// the plane z = 0, heights jittered by `jitter`: watertight, so every covered pixel is decided by
// the top-left rule on a shared edge. With a large n its triangles are smaller than a pixel.
// Two triangles per cell of a grid of (columns + 1) x (rows + 1) vertices numbered row by row,
// each cell split along a diagonal picked by `rng`.
inline std::vector<Triangle> grid_triangles(int columns, int rows, std::mt19937& rng) {
  std::vector<Triangle> triangles;
  const auto at = [columns](int i, int j) { return static_cast<std::uint32_t>(j * (columns + 1) + i); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      if (rng() & 1) {
        triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      } else {
        triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  return triangles;
}

inline Scene triangle_grid(unsigned seed, int n, double jitter) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<glm::dvec3> vertices;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      vertices.push_back({-1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n, jitter * unit(rng)});
  const std::vector<Triangle> triangles = grid_triangles(n, n, rng);
  Scene scene;
  scene.source = "grid-" + std::to_string(seed);
  append_mesh(scene, vertices, triangles, "grid");
  return scene;
}

// `count` needles: long (0.5 .. 3) and thin (1e-6 .. 1e-2 across) triangles through the box in
// every direction, crossing many tiles with a footprint of a pixel or less.
inline Scene needle_soup(unsigned seed, int count) {
  return seeded_soup(seed, count, "needle-soup", "needles", [](int, auto& unit, auto& size01) {
    const glm::dvec3 centre{unit(), unit(), unit()};
    glm::dvec3 axis{unit(), unit(), unit()}, side{unit(), unit(), unit()};
    if (glm::length(axis) < 0.1) axis = {1, 0.3, 0.1};
    axis = glm::normalize(axis) * (0.25 + 1.25 * size01());
    const double width = std::pow(10.0, -6.0 + 4.0 * size01());
    return std::array<glm::dvec3, 3>{centre - axis, centre + axis, centre + axis * (2.0 * size01() - 1.0) + width * side};
  });
}

// A fan of `needles` triangles around one shared vertex, the unit disc in z = 0 with its rim
// moved up to `wave` along z (a CAD export's disc or cone).
inline Scene needle_fan(int needles, double wave) {
  std::vector<glm::dvec3> vertices{{0, 0, 0}};
  std::vector<Triangle> triangles;
  for (int k = 0; k < needles; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / needles;
    vertices.push_back({std::cos(a), std::sin(a), wave * std::sin(7.0 * a)});
    triangles.push_back({0, static_cast<std::uint32_t>(k + 1), static_cast<std::uint32_t>((k + 1) % needles + 1)});
  }
  Scene scene;
  scene.source = "needle-fan-" + std::to_string(needles);
  append_mesh(scene, vertices, triangles, "fan");
  return scene;
}

// `base` followed by a second copy of all its triangles (same vertices, later ids): every pixel
// is an exact depth tie, which the first-drawn triangle must win.
inline Scene with_duplicates(const Scene& base) {
  Scene scene;
  scene.source = base.source.string() + "-twice";
  std::vector<Triangle> local;
  for (const Triangle& t : base.triangles) local.push_back(t);
  append_mesh(scene, base.vertices, local, "first");
  append_mesh(scene, base.vertices, local, "second");
  return scene;
}

// A camera looking at the box [-1, 1]^3 from a random direction; sometimes from inside it, with the
// near plane cutting triangles.
inline Camera random_camera(unsigned seed, int width, int height) {
  std::mt19937 rng(seed * 7919u + 17u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  glm::dvec3 direction{unit(rng), unit(rng), unit(rng)};
  if (glm::length(direction) < 0.1) direction = {0.3, 0.5, 1.0};
  direction = glm::normalize(direction);
  const double distance = (seed % 4 == 0) ? 0.6 : 4.0;
  Camera c;
  c.eye = distance * direction;
  c.target = {unit(rng) * 0.2, unit(rng) * 0.2, unit(rng) * 0.2};
  c.up = std::abs(direction.y) > 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  c.fov_y_deg = 40.0 + 30.0 * (unit(rng) + 1.0);
  c.width = width;
  c.height = height;
  c.near = (seed % 4 == 0) ? 0.05 : 0.5;
  c.far = 20.0;
  return c;
}

}  // namespace sightline::testing
