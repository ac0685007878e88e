#include "bsp/traversal.hpp"

#include <algorithm>
#include <glm/geometric.hpp>

#include "mesh/error.hpp"
#include "raster/view_transform.hpp"

namespace sightline::bsp {

TraversalStats& TraversalStats::operator+=(const TraversalStats& o) {
  nodes_visited += o.nodes_visited;
  subtrees_culled += o.subtrees_culled;
  fragments_visited += o.fragments_visited;
  eye_on_plane += o.eye_on_plane;
  predicates += o.predicates;
  return *this;
}

ViewFrustum make_view_frustum(const Camera& camera) {
  const raster::ViewTransform v = raster::make_view_transform(camera);
  // A plane through the eye with normal n: dot(n, p - eye) >= 0.
  const auto through_eye = [&](const glm::dvec3& n) { return glm::dvec4(n, -glm::dot(n, v.eye)); };
  ViewFrustum f;
  f.planes[0] = glm::dvec4(v.forward, -glm::dot(v.forward, v.eye) - v.near);  // depth >= near
  f.planes[1] = glm::dvec4(-v.forward, glm::dot(v.forward, v.eye) + v.far);   // depth <= far
  // |x_clip| <= w and |y_clip| <= w: the screen edges.
  f.planes[2] = through_eye(v.forward + v.right * v.scale_x);
  f.planes[3] = through_eye(v.forward - v.right * v.scale_x);
  f.planes[4] = through_eye(v.forward + v.up * v.scale_y);
  f.planes[5] = through_eye(v.forward - v.up * v.scale_y);
  return f;
}

bool box_outside_frustum(const ViewFrustum& frustum, const std::array<float, 3>& lo, const std::array<float, 3>& hi) {
  const glm::dvec3 l(lo[0], lo[1], lo[2]), h(hi[0], hi[1], hi[2]);
  if (!(glm::all(glm::lessThanEqual(l, h)))) return false;  // empty or NaN: never cull on it
  for (const glm::dvec4& p : frustum.planes) {
    const glm::dvec3 n(p);
    // The corner farthest along the normal decides; the margin (relative to the terms) covers
    // rounding in this test and in the rasterizer's own clip decisions.
    const glm::dvec3 corner(n.x >= 0 ? h.x : l.x, n.y >= 0 ? h.y : l.y, n.z >= 0 ? h.z : l.z);
    const double value = glm::dot(n, corner) + p.w;
    const double scale = std::abs(n.x * corner.x) + std::abs(n.y * corner.y) + std::abs(n.z * corner.z) + std::abs(p.w);
    if (value < -1e-9 * scale) return true;
  }
  return false;
}

std::vector<std::uint32_t> fragment_order(const BspTree& tree, const glm::dvec3& eye, VisitOrder order,
                                          const ViewFrustum* frustum, TraversalStats& stats) {
  std::vector<std::uint32_t> result;
  result.reserve(tree.fragments.size());
  visit_fragments(tree, eye, order, frustum, [&](std::uint32_t f) { result.push_back(f); }, stats);
  return result;
}

}  // namespace sightline::bsp
