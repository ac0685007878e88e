// Scenes drawn in screen space for the exact area tests: a camera looking down -Z from the origin
// and polygons placed by their pixel coordinates at a chosen depth.
#pragma once

#include <string>
#include <vector>

#include "core/view_transform.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::testing {

// A width x height image (4 x 4 by default) with a 90 degree vertical field of view looking down
// -Z from the origin.
inline Camera screen_camera(int width = 4, int height = 4) {
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.fov_y_deg = 90.0;
  c.width = width;
  c.height = height;
  c.near = 0.01;
  c.far = 100.0;
  return c;
}

// The world point at linear depth w that projects to pixel coordinates (sx, sy) of `camera`.
inline glm::dvec3 at_pixel(const Camera& camera, double sx, double sy, double w) {
  const ViewTransform view = make_view_transform(camera);
  return {(2.0 * sx / view.width - 1.0) * w / view.scale_x, (1.0 - 2.0 * sy / view.height) * w / view.scale_y, -w};
}

// Appends the screen polygon (sx, sy) of `camera` at depth w as a fan of triangles.
inline void append_screen_polygon(Scene& scene, const Camera& camera, const std::vector<glm::dvec2>& screen, double w,
                                  glm::vec3 color, const std::string& name) {
  std::vector<glm::dvec3> vertices;
  std::vector<Triangle> triangles;
  for (const glm::dvec2& p : screen) vertices.push_back(at_pixel(camera, p.x, p.y, w));
  for (std::uint32_t k = 1; k + 1 < screen.size(); ++k) triangles.push_back({0, k, k + 1});
  append_mesh(scene, vertices, triangles, name, color);
}

}  // namespace sightline::testing
