// analyze_mesh: closedness, orientation, boundary/non-manifold/duplicate/degenerate counts and
// signed volume on small meshes worked by hand.
#include "mesh/mesh_report.hpp"

#include <gtest/gtest.h>

namespace sightline {
namespace {

// An axis-aligned cube of side s, 12 outward-facing (counter-clockwise seen from outside) triangles.
std::vector<glm::dvec3> cube_positions(double s) {
  return {{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 0}, {0, 0, s}, {s, 0, s}, {s, s, s}, {0, s, s}};
}
std::vector<Triangle> cube_triangles() {
  return {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
          {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
}

TEST(MeshReport, ClosedCubeIsClosedAndConsistentWithVolumeSideCubed) {
  const MeshReport r = analyze_mesh(cube_positions(2.0), cube_triangles());
  EXPECT_EQ(r.triangles, 12u);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.nonmanifold_edges, 0u);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.degenerate_triangles, 0u);
  EXPECT_EQ(r.duplicate_triangles, 0u);
  EXPECT_EQ(r.unreferenced_vertices, 0u);
  EXPECT_NEAR(r.signed_volume, 8.0, 1e-12);
}

TEST(MeshReport, InsideOutCubeHasNegativeVolume) {
  std::vector<Triangle> t = cube_triangles();
  for (Triangle& tri : t) std::swap(tri[1], tri[2]);
  const MeshReport r = analyze_mesh(cube_positions(3.0), t);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_NEAR(r.signed_volume, -27.0, 1e-12);
}

// Summed about the origin, det(a, b, c) of a unit cube at 1e6 cancels to noise of either sign
// (and back-face culling would then remove the visible faces).
TEST(MeshReport, VolumeKeepsItsSignAndValueFarFromTheOrigin) {
  for (const double offset : {1e3, 1e6, 1e8, -3e7}) {
    std::vector<glm::dvec3> p = cube_positions(1.0);
    for (glm::dvec3& v : p) v += glm::dvec3(offset, -offset, offset);
    EXPECT_NEAR(analyze_mesh(p, cube_triangles()).signed_volume, 1.0, 1e-6) << "offset " << offset;
    std::vector<Triangle> t = cube_triangles();
    for (Triangle& tri : t) std::swap(tri[1], tri[2]);
    EXPECT_NEAR(analyze_mesh(p, t).signed_volume, -1.0, 1e-6) << "offset " << offset;
  }
}

TEST(MeshReport, FlippingOneTriangleMakesItsThreeEdgesInconsistent) {
  std::vector<Triangle> t = cube_triangles();
  std::swap(t[5][1], t[5][2]);
  const MeshReport r = analyze_mesh(cube_positions(1.0), t);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.consistently_oriented);
  EXPECT_EQ(r.inconsistent_edges, 3u);
}

TEST(MeshReport, RemovingOneTriangleLeavesThreeBoundaryEdges) {
  std::vector<Triangle> t = cube_triangles();
  t.erase(t.begin() + 7);
  const MeshReport r = analyze_mesh(cube_positions(1.0), t);
  EXPECT_FALSE(r.closed);
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_EQ(r.boundary_edges, 3u);
}

TEST(MeshReport, CountsDuplicateTriangleWhateverItsWinding) {
  std::vector<Triangle> t = cube_triangles();
  t.push_back({2, 0, 1});  // same vertex set as triangle 0
  t.push_back({1, 2, 0});  // and again, same winding
  const MeshReport r = analyze_mesh(cube_positions(1.0), t);
  EXPECT_EQ(r.duplicate_triangles, 2u);
  EXPECT_EQ(r.nonmanifold_edges, 3u);  // each of its three edges now has four triangles
  EXPECT_FALSE(r.closed);
}

TEST(MeshReport, CountsDuplicatesOnMeshesBeyondThePackedKeysVertexRange) {
  // Above 2^21 vertices a sorted index triple no longer packs into 64 bits: the triples are
  // sorted as they are. The same cube, moved to the top of such a vertex array.
  constexpr std::uint32_t kBase = (std::uint32_t{1} << 21) + 5;
  std::vector<glm::dvec3> positions(kBase, glm::dvec3(0.0));
  for (const glm::dvec3& p : cube_positions(1.0)) positions.push_back(p);
  std::vector<Triangle> t = cube_triangles();
  t.push_back({2, 0, 1});
  t.push_back({1, 2, 0});
  t.push_back({0, 1, 3});  // no duplicate: another vertex set
  for (Triangle& tri : t)
    for (std::uint32_t& v : tri) v += kBase;
  const MeshReport r = analyze_mesh(positions, t);
  EXPECT_EQ(r.duplicate_triangles, 2u);
  EXPECT_EQ(r.unreferenced_vertices, kBase);
}

TEST(MeshReport, OpenSquareIsNotClosed) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const MeshReport r = analyze_mesh(p, std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}});
  EXPECT_FALSE(r.closed);
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_EQ(r.boundary_edges, 4u);
}

TEST(MeshReport, CountsDegenerateTrianglesAndLeavesThemOutOfEdgesAndVolume) {
  std::vector<glm::dvec3> p = cube_positions(1.0);
  p.push_back({0.5, 0, 0});  // on edge 0-1
  std::vector<Triangle> t = cube_triangles();
  t.push_back({0, 0, 6});  // repeated index: no edges
  t.push_back({0, 8, 1});  // collinear: zero area, but its edges count
  const MeshReport r = analyze_mesh(p, t);
  EXPECT_EQ(r.degenerate_triangles, 2u);
  EXPECT_NEAR(r.signed_volume, 1.0, 1e-12);
  EXPECT_EQ(r.boundary_edges, 2u);     // 0-8 and 8-1
  EXPECT_EQ(r.nonmanifold_edges, 1u);  // 0-1 now has three triangles
}

TEST(MeshReport, CountsNonManifoldEdgeAndUnreferencedVertices) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {9, 9, 9}};
  const MeshReport r = analyze_mesh(p, std::vector<Triangle>{{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  EXPECT_EQ(r.nonmanifold_edges, 1u);
  EXPECT_EQ(r.boundary_edges, 6u);
  EXPECT_EQ(r.unreferenced_vertices, 1u);
  EXPECT_FALSE(r.closed);
}

TEST(MeshReport, EmptyMeshIsNotClosed) {
  const MeshReport r = analyze_mesh(std::vector<glm::dvec3>{{0, 0, 0}}, std::vector<Triangle>{});
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.unreferenced_vertices, 1u);
}

}  // namespace
}  // namespace sightline
