#include "check/check_views.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "mesh/camera_fit.hpp"

namespace sightline::check {

Camera sphere_view(const Bounds& bounds, std::uint64_t i, std::uint64_t n, int width, int height, double fov_y_deg) {
  const Camera framed = frame_bounds(bounds, width, height, fov_y_deg);
  const double distance = glm::length(framed.eye - framed.target);
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  // Fibonacci sphere: evenly spaced heights, longitudes advancing by the golden angle; the
  // half-step offset keeps the poles (where up would be parallel to the view) out.
  const double k = static_cast<double>(i);
  const double z = 1.0 - (2.0 * k + 1.0) / static_cast<double>(n);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = golden_angle * k;
  const glm::dvec3 direction{r * std::cos(phi), z, r * std::sin(phi)};
  Camera c = framed;
  c.eye = framed.target + distance * direction;
  c.up = std::abs(direction.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  fit_clip_planes(c, bounds);
  return c;
}

std::vector<Camera> sphere_views(const Bounds& bounds, int n, int width, int height, double fov_y_deg) {
  std::vector<Camera> views;
  for (int i = 0; i < n; ++i)
    views.push_back(sphere_view(bounds, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(n), width, height, fov_y_deg));
  return views;
}

}  // namespace sightline::check
