#include "bsp/traversal.hpp"

#include <algorithm>
#include <glm/geometric.hpp>

#include "core/invariant.hpp"
#include "core/view_transform.hpp"

namespace sightline::bsp {

ViewPoint view_point(const Camera& camera) {
  if (!camera.orthographic) return ViewPoint(camera.eye);
  return ViewPoint(-make_view_transform(camera).forward, true);
}

ViewFrustum make_view_frustum(const Camera& camera) {
  const ViewTransform v = make_view_transform(camera);
  if (v.orthographic) {
    // depth in [near, far], |x_clip| <= 1 and |y_clip| <= 1 with x_clip = scale_x right . (p - eye).
    const glm::dvec3 ax = v.right * v.scale_x, ay = v.up * v.scale_y;
    ViewFrustum f;
    f.planes[0] = glm::dvec4(v.forward, -glm::dot(v.forward, v.eye) - v.near);
    f.planes[1] = glm::dvec4(-v.forward, glm::dot(v.forward, v.eye) + v.far);
    f.planes[2] = glm::dvec4(ax, 1.0 - glm::dot(ax, v.eye));
    f.planes[3] = glm::dvec4(-ax, 1.0 + glm::dot(ax, v.eye));
    f.planes[4] = glm::dvec4(ay, 1.0 - glm::dot(ay, v.eye));
    f.planes[5] = glm::dvec4(-ay, 1.0 + glm::dot(ay, v.eye));
    return f;
  }
  // A plane through the eye with normal n: dot(n, p - eye) >= 0.
  const auto through_eye = [&](const glm::dvec3& n) { return glm::dvec4(n, -glm::dot(n, v.eye)); };
  ViewFrustum f;
  f.planes[0] = glm::dvec4(v.forward, -glm::dot(v.forward, v.eye) - v.near);  // depth >= near
  f.planes[1] = glm::dvec4(-v.forward, glm::dot(v.forward, v.eye) + v.far);   // depth <= far
  // |x_clip| <= w and |y_clip| <= w: the screen edges.
  f.planes[2] = through_eye(v.forward + v.clip_x_axis());
  f.planes[3] = through_eye(v.forward - v.clip_x_axis());
  f.planes[4] = through_eye(v.forward + v.clip_y_axis());
  f.planes[5] = through_eye(v.forward - v.clip_y_axis());
  return f;
}

std::uint32_t classify_box(const ViewFrustum& frustum, const std::array<float, 3>& lo, const std::array<float, 3>& hi,
                           std::uint32_t mask) {
  const glm::dvec3 l(lo[0], lo[1], lo[2]), h(hi[0], hi[1], hi[2]);
  if (!(glm::all(glm::lessThanEqual(l, h)))) return mask;  // empty or NaN: never decide on it
  for (std::uint32_t i = 0; i < 6; ++i) {
    if (!(mask & (1u << i))) continue;
    const glm::dvec4& p = frustum.planes[i];
    const glm::dvec3 n(p);
    // The corners farthest along and against the normal decide.
    const glm::dvec3 far(n.x >= 0 ? h.x : l.x, n.y >= 0 ? h.y : l.y, n.z >= 0 ? h.z : l.z);
    const glm::dvec3 near(n.x >= 0 ? l.x : h.x, n.y >= 0 ? l.y : h.y, n.z >= 0 ? l.z : h.z);
    const double margin = 1e-9 * (std::abs(n.x * far.x) + std::abs(n.y * far.y) + std::abs(n.z * far.z) +
                                  std::abs(n.x * near.x) + std::abs(n.y * near.y) + std::abs(n.z * near.z) + std::abs(p.w));
    if (glm::dot(n, far) + p.w < -margin) return kOutside;
    if (glm::dot(n, near) + p.w > margin) mask &= ~(1u << i);  // wholly inside: children need not test it
  }
  return mask;
}

void compute_order(const Tree& tree, const ViewPoint& eye, VisitOrder order, const ViewFrustum* frustum,
                   TraversalScratch& scratch, TraversalStats& stats) {
  const std::size_t n = tree.traversal.size();
  SL_CHECK(tree.nodes.size() == n);
  scratch.start.resize(n);
  scratch.planes.resize(n);
  scratch.order.resize(tree.fragments.size());
  if (n == 0) return;
  scratch.start[0] = 0;
  scratch.planes[0] = static_cast<std::uint8_t>(frustum ? kAllPlanes : 0u);
  const bool back_to_front = order == VisitOrder::BackToFront;
  const double eye_l1 = std::abs(eye.point.x) + std::abs(eye.point.y) + std::abs(eye.point.z);
  std::uint32_t* out = scratch.order.data();
  std::uint64_t visited = 0, culled = 0, fragments = 0;  // in registers, added to stats at the end
  for (std::uint32_t i = 0; i < n;) {
    const TraversalNode& node = tree.traversal[i];
    const std::uint32_t begin = scratch.start[i];
    // Cull the subtree (its places in the order stay empty), or narrow the planes its children test.
    std::uint32_t planes = scratch.planes[i];
    if (planes != 0 && (planes = classify_box(*frustum, tree.nodes[i].lo, tree.nodes[i].hi, planes)) == kOutside) {
      ++culled;
      std::fill(out + begin, out + begin + node.subtree_fragments, kNone);
      i = node.subtree_end;
      continue;
    }
    ++visited;
    // Far side first back to front, near side first front to back.
    const bool in_front = eye_side(tree, i, eye, eye_l1, stats) > 0;
    const bool back_first = back_to_front == in_front;
    const std::uint32_t back_fragments = node.has_back ? tree.traversal[i + 1].subtree_fragments : 0;
    const std::uint32_t front_fragments = node.subtree_fragments - node.fragment_count - back_fragments;
    const std::uint32_t own = begin + (back_first ? back_fragments : front_fragments);
    const std::uint32_t after = own + node.fragment_count;
    // The node's coplanar fragments: highest list position first back to front.
    for (std::uint32_t k = 0; k < node.fragment_count; ++k)
      out[own + k] = back_to_front ? node.first_fragment + node.fragment_count - 1 - k : node.first_fragment + k;
    fragments += node.fragment_count;
    if (node.has_back) {
      scratch.start[i + 1] = back_first ? begin : after;
      scratch.planes[i + 1] = static_cast<std::uint8_t>(planes);
    }
    if (node.front != kNone) {
      scratch.start[node.front] = back_first ? after : begin;
      scratch.planes[node.front] = static_cast<std::uint8_t>(planes);
    }
    ++i;  // preorder: every node's start was set by its parent before the sweep reaches it
  }
  stats.nodes_visited += visited;
  stats.subtrees_culled += culled;
  stats.fragments_visited += fragments;
}

std::vector<std::uint32_t> fragment_order(const Tree& tree, const ViewPoint& eye, VisitOrder order,
                                          const ViewFrustum* frustum, TraversalStats& stats) {
  std::vector<std::uint32_t> result;
  result.reserve(tree.fragments.size());
  visit_fragments(tree, eye, order, frustum, [&](std::uint32_t f) { result.push_back(f); }, stats);
  return result;
}

}  // namespace sightline::bsp
