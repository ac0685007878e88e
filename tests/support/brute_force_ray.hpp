// A brute-force oracle for one ray: every triangle tested in double (Moller-Trumbore), with
// margins that mark as unsure the rays a float32 or fixed-point renderer may answer either way.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>

#include <sightline/frame.hpp>
#include <sightline/scene.hpp>

namespace sightline::testing {

// The nearest hit of the ray o + t d (t in [near, far]) over every triangle, in double: Moller and
// Trumbore with a margin, so that pixels whose answer float32 could flip are reported as unsure.
struct BruteHit {
  std::uint32_t id = kNoHit;
  double t = 0.0;
  bool unsure = false;
};

inline BruteHit brute_force_hit(const Scene& scene, const glm::dvec3& o, const glm::dvec3& d, double near, double far,
                                double edge_margin = 1e-4, double depth_margin = 1e-4) {
  const double kEdgeMargin = edge_margin, kDepthMargin = depth_margin;
  BruteHit best;
  best.t = far;
  double second = far;
  double nearest_doubtful = HUGE_VAL;  // the nearest hit that is near an edge or a clip plane
  for (std::uint32_t i = 0; i < scene.triangles.size(); ++i) {
    const Triangle& tri = scene.triangles[i];
    const glm::dvec3 a = scene.vertices[tri[0]], b = scene.vertices[tri[1]], c = scene.vertices[tri[2]];
    const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) continue;
    const glm::dvec3 s = o - a;
    const double u = glm::dot(s, p) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
    const double w = 1.0 - u - v;
    if (u < -kEdgeMargin || v < -kEdgeMargin || w < -kEdgeMargin || t < near - kDepthMargin || t > far + kDepthMargin)
      continue;
    const bool near_edge = u < kEdgeMargin || v < kEdgeMargin || w < kEdgeMargin || t < near + kDepthMargin ||
                           t > far - kDepthMargin;
    if (near_edge) {
      nearest_doubtful = std::min(nearest_doubtful, t);
      continue;
    }
    if (t < best.t) {
      second = best.t;
      best.t = t;
      best.id = i;
    } else {
      second = std::min(second, t);
    }
  }
  // Doubtful: a second surface within the depth margin, or a doubtful hit that could be in front.
  if ((best.id != kNoHit && second - best.t < kDepthMargin) || nearest_doubtful < best.t + kDepthMargin) best.unsure = true;
  return best;
}

}  // namespace sightline::testing
