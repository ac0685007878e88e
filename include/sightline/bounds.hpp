// Axis-aligned bounding box in double precision.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <limits>

namespace sightline {

struct Bounds {
  glm::dvec3 min{std::numeric_limits<double>::infinity()};
  glm::dvec3 max{-std::numeric_limits<double>::infinity()};

  bool empty() const { return !(min.x <= max.x && min.y <= max.y && min.z <= max.z); }
  void extend(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void extend(const Bounds& b) {
    if (b.empty()) return;
    extend(b.min);
    extend(b.max);
  }
  glm::dvec3 center() const { return 0.5 * (min + max); }
  glm::dvec3 extent() const { return max - min; }
  double diagonal() const { return empty() ? 0.0 : glm::length(max - min); }
  bool contains(const glm::dvec3& p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z && p.z <= max.z;
  }
  // Euclidean distance from p to the box (0 inside).
  double distance_to(const glm::dvec3& p) const {
    const glm::dvec3 d = glm::max(glm::max(min - p, p - max), glm::dvec3(0.0));
    return glm::length(d);
  }
  // Distance from p to the farthest corner of the box.
  double farthest_distance(const glm::dvec3& p) const {
    const glm::dvec3 d = glm::max(glm::abs(p - min), glm::abs(p - max));
    return glm::length(d);
  }
};

}  // namespace sightline
