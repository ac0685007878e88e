#include "bsp/audit_tree.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <fmt/format.h>

#include <optional>
#include <vector>

namespace sightline::bsp {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using EPoint = K::Point_3;
using EPlane = K::Plane_3;

EPoint exact_point(const glm::dvec3& p) { return {p.x, p.y, p.z}; }
EPlane exact_plane(const PlanePoints& p) { return {exact_point(p[0]), exact_point(p[1]), exact_point(p[2])}; }

// Vertex k of a fragment is where its triangle's plane meets the planes of its edges k-1 and k.
std::optional<std::vector<EPoint>> exact_vertices(const Scene& scene, const Tree& tree, const Fragment& f) {
  const Triangle& tri = scene.triangles[f.triangle];
  const glm::dvec3 apex = apex_point(scene.vertices[tri[0]], scene.vertices[tri[1]], scene.vertices[tri[2]]);
  const EPlane support = exact_plane(triangle_plane(scene, f.triangle));
  std::vector<EPoint> vertices;
  for (std::uint32_t k = 0; k < f.corner_count; ++k) {
    const FragmentCorner& previous = tree.corners[f.first_corner + (k + f.corner_count - 1) % f.corner_count];
    const FragmentCorner& corner = tree.corners[f.first_corner + k];
    const auto meet = CGAL::intersection(support, exact_plane(plane_points(scene, f.triangle, previous.edge, apex)),
                                         exact_plane(plane_points(scene, f.triangle, corner.edge, apex)));
    const EPoint* point = meet ? boost::get<EPoint>(&*meet) : nullptr;
    if (!point) return std::nullopt;
    vertices.push_back(*point);
  }
  return vertices;
}

struct Ancestor {
  EPlane plane;
  CGAL::Oriented_side side;  // the side the subtree is on
};

void note(TreeAudit& audit, std::uint64_t& counter, const std::string& what) {
  if (audit.first_violation.empty()) audit.first_violation = what;
  ++counter;
}

}  // namespace

TreeAudit audit_tree(const Scene& scene, const Tree& tree) {
  TreeAudit audit;
  if (tree.nodes.empty()) return audit;
  // Depth first with an explicit stack, each entry carrying the planes above it.
  struct Item {
    std::uint32_t node;
    std::vector<Ancestor> path;
  };
  std::vector<Item> stack{{0, {}}};
  while (!stack.empty()) {
    Item item = std::move(stack.back());
    stack.pop_back();
    const Node& node = tree.nodes[item.node];
    const EPlane plane = exact_plane(triangle_plane(scene, node.splitter));
    for (std::uint32_t f = node.first_fragment; f < node.first_fragment + node.fragment_count; ++f) {
      ++audit.fragments;
      const auto vertices = exact_vertices(scene, tree, tree.fragments[f]);
      if (!vertices) {
        note(audit, audit.unconstructible, fmt::format("fragment {}: its corner planes do not meet in points", f));
        continue;
      }
      for (const EPoint& v : *vertices) {
        ++audit.side_tests;
        if (plane.oriented_side(v) != CGAL::ON_ORIENTED_BOUNDARY)
          note(audit, audit.off_plane, fmt::format("fragment {} of node {} is off its node's plane", f, item.node));
        for (const Ancestor& a : item.path) {
          ++audit.side_tests;
          const CGAL::Oriented_side side = a.plane.oriented_side(v);
          if (side != a.side && side != CGAL::ON_ORIENTED_BOUNDARY)
            note(audit, audit.wrong_side, fmt::format("fragment {} of node {} is on the wrong side of an ancestor", f, item.node));
        }
      }
    }
    for (int s = 0; s < 2; ++s) {
      const std::uint32_t child = node.child[s];
      if (child == kNone) continue;
      if (child <= item.node || child >= tree.nodes.size()) {
        note(audit, audit.unplaced, fmt::format("node {}: child {} not in preorder", item.node, child));
        continue;
      }
      Item next{child, item.path};
      next.path.push_back({plane, s ? CGAL::ON_POSITIVE_SIDE : CGAL::ON_NEGATIVE_SIDE});
      stack.push_back(std::move(next));
    }
  }
  if (audit.fragments != tree.fragments.size())
    note(audit, audit.unplaced, fmt::format("{} of {} fragments are in no node", tree.fragments.size() - audit.fragments,
                                            tree.fragments.size()));
  return audit;
}

}  // namespace sightline::bsp
