// triangulate_faces: convex faces fanned in order, concave faces ear-clipped inside their own
// area, degenerate faces fanned, always degree - 2 triangles per face.
#include <cmath>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <numbers>
#include <random>

#include "mesh/mesh_file.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

MeshData polygon_mesh(const std::vector<glm::dvec3>& points) {
  MeshData mesh;
  mesh.positions = points;
  mesh.face_starts = {0};
  for (std::uint32_t i = 0; i < points.size(); ++i) mesh.face_indices.push_back(i);
  mesh.face_starts.push_back(static_cast<std::uint32_t>(points.size()));
  return mesh;
}

glm::dvec3 area_vector(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return 0.5 * glm::cross(b - a, c - a);
}

// Winding-number test for a point in a polygon of the z = 0 plane.
bool inside_xy(const std::vector<glm::dvec3>& polygon, const glm::dvec2& p) {
  int winding = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3& a = polygon[i];
    const glm::dvec3& b = polygon[(i + 1) % polygon.size()];
    const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
    if (a.y <= p.y && b.y > p.y && side > 0) ++winding;
    if (a.y > p.y && b.y <= p.y && side < 0) --winding;
  }
  return winding != 0;
}

// Checks a triangulation of a counter-clockwise z = 0 polygon: n - 2 triangles, each facing +z
// and lying inside the polygon, with areas summing to the polygon's.
void expect_valid_triangulation(const std::vector<glm::dvec3>& polygon, const std::vector<Triangle>& triangles) {
  ASSERT_EQ(triangles.size(), polygon.size() - 2);
  double polygon_area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    polygon_area += area_vector(glm::dvec3(0), polygon[i], polygon[(i + 1) % polygon.size()]).z;
  double sum = 0.0;
  for (const Triangle& t : triangles) {
    const glm::dvec3 a = polygon[t[0]], b = polygon[t[1]], c = polygon[t[2]];
    const double area = area_vector(a, b, c).z;
    EXPECT_GE(area, 0.0);
    sum += area;
    const glm::dvec3 centroid = (a + b + c) / 3.0;
    if (area > 1e-9 * polygon_area) {
      EXPECT_TRUE(inside_xy(polygon, {centroid.x, centroid.y}));
    }
  }
  EXPECT_NEAR(sum, polygon_area, 1e-9 * polygon_area);
}

TEST(Triangulate, FansConvexPolygonInOrder) {
  const MeshData mesh = polygon_mesh({{0, 0, 0}, {2, 0, 0}, {3, 1, 0}, {2, 2, 0}, {0, 2, 0}});
  EXPECT_EQ(triangulate_faces(mesh), (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
}

TEST(Triangulate, FansConvexPolygonWithCollinearVerticesInOrder) {
  const MeshData mesh = polygon_mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}});
  EXPECT_EQ(triangulate_faces(mesh), (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
}

TEST(Triangulate, EarClipsLShapeInsideItsArea) {
  // Fanning from vertex 0 would cover the missing corner.
  const std::vector<glm::dvec3> l_shape = {{2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  expect_valid_triangulation(l_shape, triangulate_faces(polygon_mesh(l_shape)));
}

TEST(Triangulate, EarClipsArrowInsideItsArea) {
  const std::vector<glm::dvec3> arrow = {{0, 0, 0}, {4, 2, 0}, {0, 4, 0}, {1, 2, 0}};
  const std::vector<Triangle> triangles = triangulate_faces(polygon_mesh(arrow));
  expect_valid_triangulation(arrow, triangles);
  // Only the diagonal from the reflex vertex 3 stays inside.
  for (const Triangle& t : triangles) EXPECT_TRUE(t[0] == 3 || t[1] == 3 || t[2] == 3);
}

TEST(Triangulate, EarClipsTiltedConcavePolygonInItsOwnPlane) {
  const std::vector<glm::dvec3> flat = {{2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  // Rotate out of every axis plane and move far from the origin.
  const glm::dvec3 u = glm::normalize(glm::dvec3(1, 2, 3));
  const glm::dvec3 v = glm::normalize(glm::cross(u, glm::dvec3(0, 0, 1)));
  std::vector<glm::dvec3> tilted;
  for (const glm::dvec3& p : flat) tilted.push_back(glm::dvec3(1000, -2000, 500) + p.x * u + p.y * v);
  const std::vector<Triangle> a = triangulate_faces(polygon_mesh(flat));
  const std::vector<Triangle> b = triangulate_faces(polygon_mesh(tilted));
  EXPECT_EQ(a, b);  // the same ears: the projection preserves the shape
}

TEST(Triangulate, FansFacesWithRepeatedIndicesAndZeroArea) {
  MeshData mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {1, 1, 0}};
  mesh.face_indices = {0, 1, 1, 4, 3, /*collinear:*/ 0, 1, 2, 3};
  mesh.face_starts = {0, 5, 9};
  EXPECT_EQ(triangulate_faces(mesh), (std::vector<Triangle>{{0, 1, 1}, {0, 1, 4}, {0, 4, 3}, {0, 1, 2}, {0, 2, 3}}));
}

TEST(Triangulate, KeepsFaceOrderAcrossMixedFaces) {
  MeshData mesh;
  mesh.positions = {{2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}, {5, 5, 5}};
  mesh.face_indices = {0, 1, 6, 0, 1, 2, 3, 4, 5, 4, 5, 6};
  mesh.face_starts = {0, 3, 9, 12};
  const std::vector<Triangle> t = triangulate_faces(mesh);
  ASSERT_EQ(t.size(), 1u + 4u + 1u);
  EXPECT_EQ(t.front(), (Triangle{0, 1, 6}));
  EXPECT_EQ(t.back(), (Triangle{4, 5, 6}));
}

TEST(Triangulate, RandomSimplePolygonsAreCoveredExactly) {
  // Star-shaped polygons around the origin (sorted angles, random radii) are simple and usually
  // concave; the triangulation must tile each exactly.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  const int cases = 200 * sightline::testing::test_scale();
  for (int c = 0; c < cases; ++c) {
    const int n = 4 + c % 20;
    std::vector<glm::dvec3> polygon;
    for (int i = 0; i < n; ++i) {
      const double angle = 2.0 * std::numbers::pi * (i + 0.5 * radius(rng)) / n;
      const double r = radius(rng);
      polygon.push_back({r * std::cos(angle), r * std::sin(angle), 0.0});
    }
    SCOPED_TRACE(c);
    expect_valid_triangulation(polygon, triangulate_faces(polygon_mesh(polygon)));
  }
}

TEST(Triangulate, LargeConcavePolygonsAreCoveredExactly) {
  // A comb: a straight base of 101 collinear vertices, then 100 teeth.
  std::vector<glm::dvec3> comb;
  for (int i = 0; i <= 100; ++i) comb.push_back({2.0 * i, 0, 0});
  for (int i = 100; i >= 0; --i) {
    comb.push_back({2.0 * i, 10, 0});
    if (i > 0) comb.push_back({2.0 * i - 1, 1, 0});
  }
  expect_valid_triangulation(comb, triangulate_faces(polygon_mesh(comb)));

  // A 5000-vertex star: many grid cells.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  std::vector<glm::dvec3> star;
  for (int i = 0; i < 5000; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 5000;
    const double r = radius(rng);
    star.push_back({r * std::cos(angle), r * std::sin(angle), 0.0});
  }
  expect_valid_triangulation(star, triangulate_faces(polygon_mesh(star)));
}

}  // namespace
}  // namespace sightline
