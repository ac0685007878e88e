#include "app/aliasing/aliasing_scenes.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "mesh/scene_builder.hpp"

namespace sightline::app {
namespace {

constexpr int kRingSegments = 512;
const glm::vec3 kWhite{1.0f, 1.0f, 1.0f};

// Appends the annulus r0 <= r <= r1 (r0 = 0: a disk) in the plane z = 0, counter-clockwise from +z.
void append_ring(std::vector<glm::dvec3>& vertices, std::vector<Triangle>& triangles, double r0, double r1) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  for (int i = 0; i < kRingSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kRingSegments;
    vertices.push_back({r0 * std::cos(a), r0 * std::sin(a), 0.0});
    vertices.push_back({r1 * std::cos(a), r1 * std::sin(a), 0.0});
  }
  for (std::uint32_t i = 0; i < kRingSegments; ++i) {
    const std::uint32_t j = (i + 1) % kRingSegments;
    const std::uint32_t in0 = base + 2 * i, out0 = in0 + 1, in1 = base + 2 * j, out1 = in1 + 1;
    if (r0 > 0.0) triangles.push_back({in0, out0, in1});
    triangles.push_back({in1, out0, out1});
  }
}

}  // namespace

AliasingScene zone_plate_scene(int size, double edge_cycles_per_pixel) {
  // Local frequency k r / pi cycles per unit; a pixel is 2 / size units wide.
  const double k = edge_cycles_per_pixel * std::numbers::pi * size / 2.0;
  const auto boundary = [k](int m) { return std::sqrt((m + 0.5) * std::numbers::pi / k); };  // cos(k r^2) = 0
  std::vector<glm::dvec3> vertices;
  std::vector<Triangle> triangles;
  append_ring(vertices, triangles, 0.0, boundary(0));  // the white centre
  for (int j = 1; boundary(2 * j) < std::sqrt(2.0) + 0.05; ++j) append_ring(vertices, triangles, boundary(2 * j - 1), boundary(2 * j));
  AliasingScene out{"zone_plate", {}, {}};
  out.scene.source = "zone-plate";
  append_mesh(out.scene, vertices, triangles, "zone_plate", kWhite);
  // Far away with a narrow field of view: the plate [-1, 1]^2 fills the image.
  out.camera.eye = {0.0, 0.0, 20.0};
  out.camera.target = {0.0, 0.0, 0.0};
  out.camera.fov_y_deg = 2.0 * std::atan(1.0 / 20.0) * 180.0 / std::numbers::pi;
  out.camera.width = out.camera.height = size;
  out.camera.near = 1.0;
  out.camera.far = 100.0;
  return out;
}

AliasingScene checkerboard_scene(int size) {
  const double angle = 30.0 * std::numbers::pi / 180.0, c = std::cos(angle), s = std::sin(angle);
  std::vector<glm::dvec3> vertices;
  std::vector<Triangle> triangles;
  // The white squares (u + v even) of the rotated board that can be in view.
  for (int v = -220; v < 220; ++v)
    for (int u = -220; u < 220; ++u) {
      if ((u + v) % 2 != 0) continue;
      const auto world = [&](double uu, double vv) { return glm::dvec3(uu * c - vv * s, 0.0, -(uu * s + vv * c)); };
      const glm::dvec3 p[4] = {world(u, v), world(u + 1, v), world(u + 1, v + 1), world(u, v + 1)};
      const double z = p[0].z;
      if (z > 1.0 || z < -160.0 || std::abs(p[0].x) > 0.7 * -z + 3.0) continue;
      const auto base = static_cast<std::uint32_t>(vertices.size());
      vertices.insert(vertices.end(), p, p + 4);
      // Counter-clockwise seen from above (+y): (p1 - p0) x (p2 - p0) must point up.
      const bool up = glm::cross(p[1] - p[0], p[2] - p[0]).y > 0.0;
      if (up) triangles.push_back({base, base + 1, base + 2}), triangles.push_back({base, base + 2, base + 3});
      else triangles.push_back({base, base + 2, base + 1}), triangles.push_back({base, base + 3, base + 2});
    }
  AliasingScene out{"checkerboard", {}, {}};
  out.scene.source = "checkerboard";
  append_mesh(out.scene, vertices, triangles, "checkerboard", kWhite);
  out.camera.eye = {0.0, 1.0, 0.5};
  out.camera.target = {0.0, 0.25, -10.0};
  out.camera.fov_y_deg = 60.0;
  out.camera.width = out.camera.height = size;
  out.camera.near = 0.05;
  out.camera.far = 200.0;
  return out;
}

}  // namespace sightline::app
