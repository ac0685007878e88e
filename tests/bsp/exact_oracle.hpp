// The tests' independent oracle: CGAL's exact-constructions kernel (Epeck) rebuilds every fragment
// from its planes, so the tree's claims can be checked without any of the code under test.
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <vector>

#include "bsp/bsp_tree.hpp"
#include <sightline/scene.hpp>

namespace sightline::testing {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using EPoint = K::Point_3;
using EPlane = K::Plane_3;

inline EPoint exact_point(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

inline EPlane exact_plane(const PlanePoints& p) {
  return {exact_point(p[0]), exact_point(p[1]), exact_point(p[2])};
}

// The supporting plane of triangle t (oriented by its winding, as the tree's front).
inline EPlane triangle_plane(const Scene& scene, std::uint32_t t) { return exact_plane(bsp::triangle_plane(scene, t)); }

// The exact vertices of fragment f: vertex k is where T's plane meets the planes of edges k-1, k.
inline std::vector<EPoint> exact_vertices(const Scene& scene, const bsp::Tree& tree, const bsp::Fragment& f) {
  const Triangle& tri = scene.triangles[f.triangle];
  const glm::dvec3 apex = bsp::apex_point(scene.vertices[tri[0]], scene.vertices[tri[1]], scene.vertices[tri[2]]);
  const EPlane support = triangle_plane(scene, f.triangle);
  std::vector<EPoint> vertices;
  for (std::uint32_t k = 0; k < f.corner_count; ++k) {
    const bsp::FragmentCorner& previous = tree.corners[f.first_corner + (k + f.corner_count - 1) % f.corner_count];
    const bsp::FragmentCorner& corner = tree.corners[f.first_corner + k];
    const EPlane a = exact_plane(bsp::plane_points(scene, f.triangle, previous.edge, apex));
    const EPlane b = exact_plane(bsp::plane_points(scene, f.triangle, corner.edge, apex));
    const auto meet = CGAL::intersection(support, a, b);
    const EPoint* point = meet ? boost::get<EPoint>(&*meet) : nullptr;
    if (!point) throw std::runtime_error("fragment vertex: the three planes do not meet in a point");
    vertices.push_back(*point);
  }
  return vertices;
}

// Twice the area of a planar polygon projected on the coordinate plane that drops `axis`, signed.
inline K::FT projected_area2(const std::vector<EPoint>& polygon, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  K::FT sum = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const EPoint& a = polygon[i];
    const EPoint& b = polygon[(i + 1) % polygon.size()];
    sum += a[u] * b[v] - a[v] * b[u];
  }
  return sum;
}

// The axis along which triangle t's normal is largest (its projection keeps area).
inline int dominant_axis(const Scene& scene, std::uint32_t t) {
  const EPlane plane = triangle_plane(scene, t);
  const K::Vector_3 n = plane.orthogonal_vector();
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (CGAL::abs(n[i]) > CGAL::abs(n[axis])) axis = i;
  return axis;
}

}  // namespace sightline::testing
