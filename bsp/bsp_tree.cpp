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

// The float eye filter of a splitter. Error terms (eps = 2^-53), with n the double normal and P
// its permanent (bsp/exact_geometry.hpp: |n - N| <= 5 eps P per component, N exact):
// - n / |n| is within 10 eps |P| / (|n| - 5 eps |P|) of N / |N|, rounding to float adds 2^-24
//   per component: delta bounds |normal - u| per component;
// - normal . (e - a) = u . (e - a) + (normal - u) . (e - a), and |e - a|_1 <= |e|_1 + |a|_1;
// - computing normal . e and normal . a in double adds 3 eps (|e|_1 + |a|_1) each (|normal_i| <= 1 + delta).
// So slack = 1.25 (delta + 8 eps) (the 1.25 absorbs the rounding of these bounds themselves).
void fill_filter(const FilteredPlane& p, TraversalNode& out) {
  constexpr double kEps = 0x1p-53;
  const double length = glm::length(p.normal), scale = glm::length(p.permanent);
  const double denominator = length - 5.0 * kEps * scale;
  if (!p.filter_usable || !(denominator > 0.0) || !std::isfinite(length)) {
    out.slack = out.slack_offset = std::numeric_limits<float>::infinity();
    return;
  }
  const glm::dvec3 unit = p.normal / length;
  for (int i = 0; i < 3; ++i) out.normal[i] = static_cast<float>(unit[i]);
  const double delta = 10.0 * kEps * scale / denominator + 0x1p-24;
  const double slack = 1.25 * (delta + 8.0 * kEps);
  const glm::dvec3 a = p.points[0];
  const glm::dvec3 n(out.normal[0], out.normal[1], out.normal[2]);
  out.offset = glm::dot(n, a);
  const auto up = [](double x) {
    float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
  };
  out.slack = up(slack);
  out.slack_offset = up(slack * (std::abs(a.x) + std::abs(a.y) + std::abs(a.z)));
}

}  // namespace

void attach_scene_planes(Tree& tree, const Scene& scene) {
  tree.node_planes.resize(tree.nodes.size());
  tree.traversal.resize(tree.nodes.size());
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const Node& node = tree.nodes[i];
    tree.node_planes[i] = make_filtered_plane(triangle_plane(scene, node.splitter));
    TraversalNode& t = tree.traversal[i];
    SL_CHECK(node.child[0] == kNone || node.child[0] == i + 1);  // preorder
    t.front = node.child[1];
    t.has_back = node.child[0] != kNone;
    t.first_fragment = node.first_fragment;
    t.fragment_count = node.fragment_count & 0x7FFFFFFFu;
    fill_filter(tree.node_planes[i], t);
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
