#include "bsp/bsp_tree.hpp"

#include <algorithm>
#include <glm/geometric.hpp>

#include "mesh/error.hpp"

namespace sightline::bsp {

glm::dvec3 apex_point(const glm::dvec3& v0, const glm::dvec3& v1, const glm::dvec3& v2) {
  const glm::dvec3 normal = glm::cross(v1 - v0, v2 - v0);
  const double edge = std::max({glm::length(v1 - v0), glm::length(v2 - v1), glm::length(v0 - v2)});
  const double normal_length = glm::length(normal);
  // Along the rounded normal; doubling the distance until the point is off the plane exactly
  // (rounding can put a point meant to be near a tiny triangle back on its plane).
  if (normal_length > 0.0 && std::isfinite(normal_length)) {
    double distance = edge;
    for (int attempt = 0; attempt < 64; ++attempt, distance *= 2.0) {
      const glm::dvec3 apex = v0 + normal * (distance / normal_length);
      if (orient3d(v0, v1, v2, apex) != 0) return apex;
    }
  }
  // The rounded normal vanished (a near-collinear sliver): some axis leaves the plane.
  for (int axis = 0; axis < 3; ++axis) {
    double distance = std::max(edge, 1.0);
    for (int attempt = 0; attempt < 64; ++attempt, distance *= 2.0) {
      glm::dvec3 apex = v0;
      apex[axis] += distance;
      if (orient3d(v0, v1, v2, apex) != 0) return apex;
    }
  }
  SL_CHECK(!"apex_point: degenerate triangle");
  return v0;
}

PlanePoints triangle_plane(const Scene& scene, std::uint32_t t) {
  const Triangle& tri = scene.triangles[t];
  return {scene.vertices[tri[0]], scene.vertices[tri[1]], scene.vertices[tri[2]]};
}

PlanePoints plane_points(const Scene& scene, std::uint32_t own, PlaneRef ref, const glm::dvec3& apex) {
  if (!ref.is_edge()) return triangle_plane(scene, ref.triangle());
  const Triangle& tri = scene.triangles[own];
  const auto e = static_cast<std::size_t>(ref.kind());
  return {scene.vertices[tri[e]], scene.vertices[tri[(e + 1) % 3]], apex};
}

void attach_scene_planes(BspTree& tree, const Scene& scene) {
  tree.node_planes.resize(tree.nodes.size());
  for (std::size_t i = 0; i < tree.nodes.size(); ++i)
    tree.node_planes[i] = make_filtered_plane(triangle_plane(scene, tree.nodes[i].splitter));
}

}  // namespace sightline::bsp
