// Visiting a BSP tree's fragments in visibility order from any eye point, without recursion (no
// depth limit) and in one sequential sweep over the nodes.
//
// At each node the eye's side of the splitting plane is decided exactly (filtered orient3d).
// Back to front visits the far subtree, the node's coplanar fragments, then the near subtree;
// front to back the reverse. An eye exactly on a plane is treated as in front of it: every ray
// from a point of the plane stays in one open half-space (or in the plane), so neither side can
// hide the other and either order is correct. Coplanar fragments come back to front in decreasing
// list order (primitive id, then lineage), so the lowest id is drawn last and wins ties, as the
// z-buffer's first-drawn rule does; front to back in increasing order. Subtrees whose bounds lie
// wholly outside the view frustum are skipped.
//
// The order is the depth-first one, but it is computed in preorder: a node's fragments come after
// everything its first-visited subtree holds, and every subtree knows how many fragments it
// holds, so each node knows where in the order its own fragments go and where its children's
// begin. The sweep reads the nodes front to back, as memory is laid out, where a depth-first walk
// jumps around and waits on memory at every jump (4 to 5 times slower on large trees here).
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec4.hpp>
#include <vector>

#include "bsp/bsp_tree.hpp"
#include "core/exact_predicates.hpp"
#include <sightline/camera.hpp>
#include <sightline/stats.hpp>

namespace sightline::bsp {

// Where a view's rays come from: the eye, or for an orthographic view the point at infinity
// towards the viewer (direction -forward): every ray then runs from that side of a plane to the
// other, so the plane's side of it orders the two halves as an eye's side does.
struct ViewPoint {
  glm::dvec3 point{0.0};      // the eye, or the direction towards the viewer
  bool at_infinity = false;
  ViewPoint() = default;
  ViewPoint(const glm::dvec3& eye) : point(eye) {}  // NOLINT: an eye is a view point
  ViewPoint(const glm::dvec3& p, bool infinite) : point(p), at_infinity(infinite) {}
};

// The camera's: its eye, or -forward for an orthographic camera.
ViewPoint view_point(const Camera& camera);

// The six planes of a camera's view volume (near, far, left, right, bottom, top), each as
// (normal, offset) with dot(normal, p) + offset >= 0 inside.
struct ViewFrustum {
  std::array<glm::dvec4, 6> planes{};
};

// Precondition: validate_camera(camera) passed.
ViewFrustum make_view_frustum(const Camera& camera);

// Which of the planes in `mask` (bit i: plane i) the box [lo, hi] still straddles: the returned
// mask drops the planes the box is wholly inside of, and is kOutside when the box lies wholly
// outside one of them. Margins relative to the terms cover the rounding of the test (nothing the
// rasterizer could draw is culled; a box merely near a plane is kept and tested again below).
inline constexpr std::uint32_t kAllPlanes = 0x3Fu;
inline constexpr std::uint32_t kOutside = 0xFFFFFFFFu;
std::uint32_t classify_box(const ViewFrustum& frustum, const std::array<float, 3>& lo, const std::array<float, 3>& hi,
                           std::uint32_t mask);

// True when the box lies wholly outside the frustum.
inline bool box_outside_frustum(const ViewFrustum& frustum, const std::array<float, 3>& lo, const std::array<float, 3>& hi) {
  return classify_box(frustum, lo, hi, kAllPlanes) == kOutside;
}

enum class VisitOrder { BackToFront, FrontToBack };

// The float test of a filter (an EyeFilter, or a TraversalNode's copy of one): +1 when the view
// point is surely in front of the plane, -1 when surely behind, 0 when only the exact test can
// tell (also for an infinite slack). eye_l1 = |eye|_1. A view point at infinity has the side of
// its direction: normal . v within slack |v|_1 of u . v (the offset terms vanish with the
// homogeneous coordinate).
template <class Filter>
int filtered_eye_side(const Filter& f, const ViewPoint& eye, double eye_l1) {
  const glm::dvec3& e = eye.point;
  const double value =
      (static_cast<double>(f.normal[0]) * e.x + static_cast<double>(f.normal[1]) * e.y) + static_cast<double>(f.normal[2]) * e.z;
  const double distance = eye.at_infinity ? value : value - f.offset;
  const double bound = static_cast<double>(f.slack) * eye_l1 + (eye.at_infinity ? 0.0 : static_cast<double>(f.slack_offset));
  if (distance > bound) return 1;
  if (distance < -bound) return -1;
  return 0;  // NaN or an infinite bound too
}

// The exact side of plane p the view point is on: +1 (front, also when on the plane) or -1.
inline int exact_eye_side(const PlanePoints& p, const ViewPoint& eye, TraversalStats& stats) {
  ++stats.predicates.exact;
  const int side = eye.at_infinity ? orient3d_direction_exact(p[0], p[1], p[2], eye.point, &stats.predicates)
                                   : orient3d_exact(p[0], p[1], p[2], eye.point, &stats.predicates);
  if (side == 0) ++stats.eye_on_plane;
  return side >= 0 ? 1 : -1;
}

// Side of node n's plane the eye is on: +1 (front, also when on the plane) or -1, exactly: the
// float filter of TraversalNode, else orient3d on the splitter's points.
inline int eye_side(const Tree& tree, std::uint32_t n, const ViewPoint& eye, double eye_l1, TraversalStats& stats) {
  ++stats.predicates.calls;
  if (const int side = filtered_eye_side(tree.traversal[n], eye, eye_l1)) return side;
  return exact_eye_side(tree.node_planes[n].points, eye, stats);
}

// The same for the plane of triangle t (a splitter or a fragment's triangle of the tree).
inline int triangle_eye_side(const Scene& scene, const Tree& tree, std::uint32_t t, const ViewPoint& eye,
                             double eye_l1, TraversalStats& stats) {
  ++stats.predicates.calls;
  if (const int side = filtered_eye_side(tree.triangle_filters[t], eye, eye_l1)) return side;
  return exact_eye_side(triangle_plane(scene, t), eye, stats);
}

// Memory a traversal reuses from one view to the next.
struct TraversalScratch {
  std::vector<std::uint32_t> start;   // per node: where its subtree's fragments begin in the order
  std::vector<std::uint8_t> planes;   // per node: the frustum planes its parent's box straddled
  std::vector<std::uint32_t> order;   // fragment indices in order; kNone where culled
};

// Fills scratch.order with every fragment in the given order (kNone in the places of culled
// subtrees; frustum may be null). Precondition: attach_scene_planes was called on the tree.
void compute_order(const Tree& tree, const ViewPoint& eye, VisitOrder order, const ViewFrustum* frustum,
                   TraversalScratch& scratch, TraversalStats& stats);

// Calls visit(fragment index) for every fragment of the tree in the given order (frustum may be
// null: nothing is culled). Precondition: attach_scene_planes was called on the tree.
template <class Visit>
void visit_fragments(const Tree& tree, const ViewPoint& eye, VisitOrder order, const ViewFrustum* frustum,
                     Visit&& visit, TraversalStats& stats) {
  thread_local TraversalScratch scratch;
  compute_order(tree, eye, order, frustum, scratch, stats);
  for (const std::uint32_t f : scratch.order)
    if (f != kNone) visit(f);
}

// The fragment indices in visit order, for callers that want a list (and for benchmarks).
std::vector<std::uint32_t> fragment_order(const Tree& tree, const ViewPoint& eye, VisitOrder order,
                                          const ViewFrustum* frustum, TraversalStats& stats);

}  // namespace sightline::bsp
