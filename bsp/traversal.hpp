// Visiting a BSP tree's fragments in visibility order from any eye point, with an explicit stack
// (no recursion, so no depth limit).
//
// At each node the eye's side of the splitting plane is decided exactly (filtered orient3d).
// Back to front visits the far subtree, the node's coplanar fragments, then the near subtree;
// front to back the reverse. An eye exactly on a plane is treated as in front of it: every ray
// from a point of the plane stays in one open half-space (or in the plane), so neither side can
// hide the other and either order is correct. Coplanar fragments come back to front in decreasing
// list order (primitive id, then lineage), so the lowest id is drawn last and wins ties, as the
// z-buffer's first-drawn rule does; front to back in increasing order. Subtrees whose bounds lie
// wholly outside the view frustum are skipped.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec4.hpp>
#include <vector>

#include "bsp/bsp_tree.hpp"
#include "bsp/exact_geometry.hpp"
#include "mesh/camera.hpp"

namespace sightline::bsp {

// The six planes of a camera's view volume (near, far, left, right, bottom, top), each as
// (normal, offset) with dot(normal, p) + offset >= 0 inside.
struct ViewFrustum {
  std::array<glm::dvec4, 6> planes{};
};

// Precondition: validate_camera(camera) passed.
ViewFrustum make_view_frustum(const Camera& camera);

// True when the box [lo, hi] lies wholly outside one of the planes, by more than a margin that
// covers the rounding of the test (so nothing the rasterizer could draw is ever culled).
bool box_outside_frustum(const ViewFrustum& frustum, const std::array<float, 3>& lo, const std::array<float, 3>& hi);

struct TraversalStats {
  std::uint64_t nodes_visited = 0;
  std::uint64_t subtrees_culled = 0;   // skipped by the frustum test
  std::uint64_t fragments_visited = 0;
  std::uint64_t eye_on_plane = 0;      // nodes whose plane passes exactly through the eye
  PredicateStats predicates;           // eye-versus-plane tests
  TraversalStats& operator+=(const TraversalStats& o);
};

enum class VisitOrder { BackToFront, FrontToBack };

// Side of node n's plane the eye is on: +1 (front, also when on the plane) or -1, exactly.
inline int eye_side(const BspTree& tree, std::uint32_t n, const glm::dvec3& eye, TraversalStats& stats) {
  const int side = side_of_point(tree.node_planes[n], eye, stats.predicates);
  if (side == 0) ++stats.eye_on_plane;
  return side >= 0 ? 1 : -1;
}

// Calls visit(fragment index) for every fragment of the tree in the given order (frustum may be
// null: nothing is culled). Precondition: attach_scene_planes was called on the tree.
template <class Visit>
void visit_fragments(const BspTree& tree, const glm::dvec3& eye, VisitOrder order, const ViewFrustum* frustum,
                     Visit&& visit, TraversalStats& stats) {
  if (tree.nodes.empty()) return;
  // Entries: a node to expand, or (high bit set) a node whose coplanar fragments are due.
  constexpr std::uint32_t kEmit = 0x80000000u;
  std::vector<std::uint32_t> stack{0};
  const bool back_to_front = order == VisitOrder::BackToFront;
  while (!stack.empty()) {
    const std::uint32_t entry = stack.back();
    stack.pop_back();
    if (entry & kEmit) {
      const Node& node = tree.nodes[entry & ~kEmit];
      stats.fragments_visited += node.fragment_count;
      if (back_to_front)
        for (std::uint32_t f = node.first_fragment + node.fragment_count; f-- > node.first_fragment;) visit(f);
      else
        for (std::uint32_t f = node.first_fragment; f < node.first_fragment + node.fragment_count; ++f) visit(f);
      continue;
    }
    const Node& node = tree.nodes[entry];
    if (frustum && box_outside_frustum(*frustum, node.lo, node.hi)) {
      ++stats.subtrees_culled;
      continue;
    }
    ++stats.nodes_visited;
    // Pushed in reverse: the first child to visit goes on top.
    const int side = eye_side(tree, entry, eye, stats);
    const std::uint32_t near_child = node.child[side > 0 ? 1 : 0], far_child = node.child[side > 0 ? 0 : 1];
    const std::uint32_t first = back_to_front ? far_child : near_child, last = back_to_front ? near_child : far_child;
    if (last != kNone) stack.push_back(last);
    stack.push_back(entry | kEmit);
    if (first != kNone) stack.push_back(first);
  }
}

// The fragment indices in visit order, for callers that want a list (and for benchmarks).
std::vector<std::uint32_t> fragment_order(const BspTree& tree, const glm::dvec3& eye, VisitOrder order,
                                          const ViewFrustum* frustum, TraversalStats& stats);

}  // namespace sightline::bsp
