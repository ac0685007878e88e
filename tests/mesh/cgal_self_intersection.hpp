// CGAL's does_self_intersect on an indexed triangle mesh: the oracle of the self-intersection
// tests (faces sharing a vertex or an edge are judged by what else they share).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>
#include <optional>
#include <vector>

#include <sightline/scene.hpp>

namespace sightline::testing {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalSurfaceMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

// nullopt when CGAL's halfedge structure cannot hold the mesh (a vertex where two fans meet).
inline std::optional<bool> cgal_self_intersects_if_held(const std::vector<glm::dvec3>& v, const std::vector<Triangle>& t) {
  CgalSurfaceMesh mesh;
  std::vector<CgalSurfaceMesh::Vertex_index> ids;
  for (const glm::dvec3& p : v) ids.push_back(mesh.add_vertex({p.x, p.y, p.z}));
  for (const Triangle& f : t)
    if (mesh.add_face(ids[f[0]], ids[f[1]], ids[f[2]]) == CgalSurfaceMesh::null_face()) return std::nullopt;
  return CGAL::Polygon_mesh_processing::does_self_intersect(mesh);
}

// The same for meshes it must hold (a test failure otherwise).
inline bool cgal_self_intersects(const std::vector<glm::dvec3>& v, const std::vector<Triangle>& t) {
  const std::optional<bool> answer = cgal_self_intersects_if_held(v, t);
  EXPECT_TRUE(answer.has_value()) << "CGAL's Surface_mesh cannot hold the mesh";
  return answer.value_or(false);
}

}  // namespace sightline::testing
