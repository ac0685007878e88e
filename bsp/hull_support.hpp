// The convex hull of a point set, asked the questions that let a BSP build place the faces of a
// convex or nearly convex set as a chain at once instead of partitioning the whole set again for
// each (n^2 work); see TreeBuilder::peel in tree_builder_p.hpp. Every decision is an exact
// orientation test (CGAL's filtered predicates on the input coordinates); nothing is constructed.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace sightline::bsp {

struct HullSupport {
  static constexpr std::uint32_t kNotOnHull = 0xFFFFFFFFu;
  // Triangles with the same plane (on one hull face) share a group; kNotOnHull for the others.
  std::uint32_t group = kNotOnHull;
  // The side of the triangle's own plane every point of the set is on, or on the plane:
  // -1 behind (it faces out of the hull), +1 in front (it faces in).
  int rest_side = 0;
};

using PointTriangle = std::array<glm::dvec3, 3>;  // corners in winding order

// Exact coordinates as a hash key (the hull's vertices by point, the peel's distinct points).
struct PointKeyHash {
  std::size_t operator()(const glm::dvec3& p) const {
    const std::hash<double> h;
    return h(p.x) ^ (h(p.y) * 0x9E3779B97F4A7C15ull) ^ (h(p.z) * 0xC2B2AE3D27D4EB4Full);
  }
};

class ConvexHull {
 public:
  // `points` need not be distinct. A set whose points all lie in one plane has no hull faces.
  explicit ConvexHull(std::span<const glm::dvec3> points);
  ~ConvexHull();
  ConvexHull(const ConvexHull&) = delete;
  ConvexHull& operator=(const ConvexHull&) = delete;

  bool three_dimensional() const;
  bool is_vertex(const glm::dvec3& p) const;

  // Whether the triangle's plane is a supporting plane of the hull, and on which side the hull
  // lies. kNotOnHull for degenerate triangles and for those without a hull vertex among their
  // corners (a triangle inside a flat hull face, say: a safe "no").
  HullSupport support(const PointTriangle& t) const;

  // The hull vertices strictly on `side` (+1 front, -1 behind) of the triangle's plane, into
  // `out`; false (out unspecified) when there are more than `limit` or no corner of the triangle
  // is a hull vertex. Walks only the hull graph near the triangle (the vertices on one side of a
  // plane are connected in it), so a small cap costs little.
  bool vertices_beyond(const PointTriangle& t, int side, std::size_t limit, std::vector<glm::dvec3>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sightline::bsp
