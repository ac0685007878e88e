#include "bsp/bsp_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/geometric.hpp>

#include "core/invariant.hpp"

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
  throw_internal_error(__FILE__, __LINE__, "apex_point: degenerate triangle");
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

namespace {

// The float eye filter of a splitter whose double normal n is within `error` (2-norm) of its
// exact normal N. Error terms (eps = 2^-53):
// - n / |n| is within 2 error / (|n| - error) of N / |N| = u, rounding to float adds 2^-24 per
//   component: delta bounds |normal - u| per component;
// - normal . (e - a) = u . (e - a) + (normal - u) . (e - a), and |e - a|_1 <= |e|_1 + |a|_1;
// - computing normal . e and normal . a in double adds 3 eps (|e|_1 + |a|_1) each (|normal_i| <= 1 + delta).
// So slack = 1.25 (delta + 8 eps) (the 1.25 absorbs the rounding of these bounds themselves).
// Returns false (the node stays always exact) when n does not fix the normal's direction.
bool fill_filter(const glm::dvec3& a, const glm::dvec3& n, double error, EyeFilter& out) {
  constexpr double kEps = 0x1p-53;
  const double length = glm::length(n), denominator = length - error;
  if (!(denominator > 0.0) || !std::isfinite(length)) return false;
  const glm::dvec3 unit = n / length;
  for (int i = 0; i < 3; ++i) out.normal[i] = static_cast<float>(unit[i]);
  const double delta = 2.0 * error / denominator + 0x1p-24;
  const double slack = 1.25 * (delta + 8.0 * kEps);
  const glm::dvec3 rounded(out.normal[0], out.normal[1], out.normal[2]);
  out.offset = glm::dot(rounded, a);
  const auto up = [](double x) {
    float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
  };
  out.slack = up(slack);
  out.slack_offset = up(slack * (std::abs(a.x) + std::abs(a.y) + std::abs(a.z)));
  return std::isfinite(out.offset) && std::isfinite(out.slack_offset);
}

// The filter from the double normal (within 5 eps |permanent| of the exact one) when that fixes
// the unit normal to 2^-31; else from the exact normal, so that a near-collinear sliver, whose
// double normal is mostly rounding error, still gets a float eye test as tight as any plane's.
EyeFilter eye_filter(const PlanePoints& points) {
  const FilteredPlane p = make_filtered_plane(points);
  constexpr double kEps = 0x1p-53;
  const glm::dvec3& a = p.points[0];
  const double float_error = 5.0 * kEps * glm::length(p.permanent);
  EyeFilter out;
  if (p.filter_usable && float_error < 0x1p-32 * glm::length(p.normal) && fill_filter(a, p.normal, float_error, out))
    return out;
  const NormalBounds exact = exact_normal_bounds(p.points);
  const glm::dvec3 width = exact.hi - exact.lo;  // rounded: the factor below covers it and the length
  if (fill_filter(a, exact.lo, glm::length(width) * (1.0 + 0x1p-50), out)) return out;
  return EyeFilter{};
}

}  // namespace

void attach_scene_planes(Tree& tree, const Scene& scene) {
  tree.node_planes.resize(tree.nodes.size());
  tree.traversal.resize(tree.nodes.size());
  // One filter per triangle that splits a node or owns a fragment; nodes copy their splitter's.
  tree.triangle_filters.assign(scene.triangles.size(), EyeFilter{});
  std::vector<bool> filtered(scene.triangles.size(), false);
  const auto filter_of = [&](std::uint32_t t) -> const EyeFilter& {
    if (!filtered[t]) {
      tree.triangle_filters[t] = eye_filter(triangle_plane(scene, t));
      filtered[t] = true;
    }
    return tree.triangle_filters[t];
  };
  for (const Fragment& f : tree.fragments) filter_of(f.triangle);
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const Node& node = tree.nodes[i];
    tree.node_planes[i] = make_filtered_plane(triangle_plane(scene, node.splitter));
    TraversalNode& t = tree.traversal[i];
    SL_CHECK(node.child[0] == kNone || node.child[0] == i + 1);  // preorder
    t.front = node.child[1];
    t.has_back = node.child[0] != kNone;
    t.first_fragment = node.first_fragment;
    t.fragment_count = node.fragment_count & 0x7FFFFFFFu;
    const EyeFilter& f = filter_of(node.splitter);
    t.normal = f.normal;
    t.slack = f.slack;
    t.slack_offset = f.slack_offset;
    t.offset = f.offset;
  }
  // Subtree extents, children (numbered after their parent) first.
  for (std::size_t i = tree.nodes.size(); i-- > 0;) {
    TraversalNode& t = tree.traversal[i];
    t.subtree_end = static_cast<std::uint32_t>(i + 1);
    t.subtree_fragments = t.fragment_count;
    for (const std::uint32_t c : tree.nodes[i].child)
      if (c != kNone) {
        t.subtree_end = std::max(t.subtree_end, tree.traversal[c].subtree_end);
        t.subtree_fragments += tree.traversal[c].subtree_fragments;
      }
  }
}

}  // namespace sightline::bsp
