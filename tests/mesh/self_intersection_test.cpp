// find_self_intersection against CGAL's does_self_intersect (exact predicates; faces sharing a
// vertex or an edge are judged by what else they share) on closed meshes bent until they pass
// through themselves, and on hand-made cases of every kind of contact.
#include "mesh/self_intersection.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "mesh/generated_scenes.hpp"
#include "tests/mesh/cgal_self_intersection.hpp"
#include "mesh/mesh_report.hpp"
#include "tests/support/shared_manifest.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

using testing::cgal_self_intersects;

SelfIntersection ours(const std::vector<glm::dvec3>& v, const std::vector<Triangle>& t) {
  return find_self_intersection(v, t);
}

// A UV sphere whose vertices are moved in random directions by up to `amount` times its ring
// spacing (seeded): small amounts leave it embedded, larger ones fold it through itself.
std::pair<std::vector<glm::dvec3>, std::vector<Triangle>> bumpy_sphere(int rings, double amount, unsigned seed) {
  const Scene sphere = make_uv_sphere(rings, 2 * rings);
  std::vector<glm::dvec3> v = sphere.vertices;
  std::mt19937 random(seed);
  const double reach = amount * 3.14159 / rings;
  std::uniform_real_distribution<double> noise(-reach, reach);
  for (glm::dvec3& p : v) p += glm::dvec3(noise(random), noise(random), noise(random));
  return {v, sphere.triangles};
}

TEST(SelfIntersection, AgreesWithCgalOnSpheresBentThroughThemselves) {
  int found = 0, none = 0;
  for (unsigned seed = 1; seed <= 24; ++seed) {
    const double amount = 0.04 * seed;  // from a gentle ripple to folds everywhere
    const auto [v, t] = bumpy_sphere(12 + static_cast<int>(seed % 5), amount, seed);
    const bool expected = cgal_self_intersects(v, t);
    EXPECT_EQ(ours(v, t), expected ? SelfIntersection::Found : SelfIntersection::None) << "seed " << seed;
    (expected ? found : none) += 1;
  }
  EXPECT_GT(found, 4);  // both answers are exercised
  EXPECT_GT(none, 4);
}

TEST(SelfIntersection, AClosedMeshInAnyTriangleOrderIsEmbedded) {
  const Scene sphere = make_uv_sphere(40, 80);
  std::vector<Triangle> shuffled = sphere.triangles;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
  EXPECT_EQ(ours(sphere.vertices, sphere.triangles), SelfIntersection::None);
  EXPECT_EQ(ours(sphere.vertices, shuffled), SelfIntersection::None);
}

// A tetrahedron (outward) with corners p[0..3] starting at index `first`.
void append_tetrahedron(std::vector<glm::dvec3>& v, std::vector<Triangle>& t, const std::array<glm::dvec3, 4>& p) {
  const auto first = static_cast<std::uint32_t>(v.size());
  v.insert(v.end(), p.begin(), p.end());
  for (const Triangle& f : std::vector<Triangle>{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}})
    t.push_back({first + f[0], first + f[1], first + f[2]});
}

TEST(SelfIntersection, EveryKindOfContactIsFound) {
  const std::array<glm::dvec3, 4> unit{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)};
  const auto moved = [&](glm::dvec3 by) {
    std::array<glm::dvec3, 4> p = unit;
    for (glm::dvec3& q : p) q += by;
    return p;
  };
  const auto two = [&](const std::array<glm::dvec3, 4>& second) {
    std::vector<glm::dvec3> v;
    std::vector<Triangle> t;
    append_tetrahedron(v, t, unit);
    append_tetrahedron(v, t, second);
    return ours(v, t);
  };
  EXPECT_EQ(two(moved({3, 0, 0})), SelfIntersection::None);           // apart
  {
    // Beyond float's range (the boxes are infinite there): no crash and no false contact; the
    // grid cannot sort them, so the answer may be Undecided (which culls nothing).
    std::vector<glm::dvec3> v;
    std::vector<Triangle> t;
    std::array<glm::dvec3, 4> far_first = moved({1e39, 0, 0}), far_second = moved({1e39 + 1e24, 0, 0});
    append_tetrahedron(v, t, far_first);
    append_tetrahedron(v, t, far_second);
    EXPECT_NE(ours(v, t), SelfIntersection::Found);
  }
  EXPECT_EQ(two(moved({0.2, 0.2, 0.2})), SelfIntersection::Found);    // interpenetrating
  EXPECT_EQ(two(moved({1, 0, 0})), SelfIntersection::Found);          // touching at one point, by position
  EXPECT_EQ(two(moved({0, 0, 1})), SelfIntersection::Found);          // a corner on the other's vertex
  EXPECT_EQ(two(moved({0.1, 0.1, -1})), SelfIntersection::Found);     // a corner through a face
  EXPECT_EQ(two(moved({1e-9, 0, 0})), SelfIntersection::Found);       // nearly coincident
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  append_tetrahedron(v, t, unit);
  EXPECT_EQ(ours(v, t), SelfIntersection::None);  // one tetrahedron: every pair shares an edge
  // Two faces folded flat onto each other across their shared edge (coplanar, same side).
  EXPECT_EQ(ours({{0, 0, 0}, {1, 0, 0}, {0.3, 1, 0}, {0.6, 1, 0}}, {{0, 1, 2}, {1, 0, 3}}), SelfIntersection::Found);
  EXPECT_EQ(ours({{0, 0, 0}, {1, 0, 0}, {0.3, 1, 0}, {0.6, -1, 0}}, {{0, 1, 2}, {1, 0, 3}}), SelfIntersection::None);
  // Sharing a vertex: coplanar corners overlapping or not, and a fold that crosses the other.
  EXPECT_EQ(ours({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0.2, 0}}, {{0, 1, 2}, {0, 3, 4}}), SelfIntersection::Found);
  EXPECT_EQ(ours({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}, {{0, 1, 2}, {0, 3, 4}}), SelfIntersection::None);
  EXPECT_EQ(ours({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}, {0.3, 0.3, -1}}, {{0, 1, 2}, {0, 3, 4}}), SelfIntersection::Found);
  EXPECT_EQ(ours({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}, {-0.3, 0.3, 1}}, {{0, 1, 2}, {0, 3, 4}}), SelfIntersection::None);
  // An edge from the shared vertex lying in the other's plane, inside its corner.
  EXPECT_EQ(ours({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 0}, {0, 0, 1}}, {{0, 1, 2}, {0, 3, 4}}), SelfIntersection::Found);
  EXPECT_EQ(ours({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.2, 0.2, 0}, {0, 0, 1}}, {{0, 1, 2}, {0, 3, 4}}), SelfIntersection::None);
  // Degenerate triangles take no part.
  EXPECT_EQ(ours({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0.5, 0, 0}}, {{0, 1, 2}, {0, 3, 1}}), SelfIntersection::None);
}

// Every shared solid (closed and consistently oriented), as the mesh report
// decides it at load, against CGAL on the same triangles (meshes CGAL's halfedge structure cannot
// hold, with a vertex where two fans meet, are left out).
TEST(SelfIntersection, AgreesWithCgalOnEverySharedSolid) {
  SL_REQUIRE_SHARED_MESHES();
  int compared = 0, found = 0;
  for (const testing::SharedMesh& shared : testing::shared_meshes()) {
    const Scene scene = load_scene(shared.file);
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
      const MeshReport& report = scene.meshes[m].report;
      if (!is_solid(report)) continue;
      std::vector<Triangle> triangles;
      for (std::size_t t = 0; t < scene.triangles.size(); ++t)
        if (scene.triangle_mesh[t] == m) triangles.push_back(scene.triangles[t]);
      const std::optional<bool> held = testing::cgal_self_intersects_if_held(scene.vertices, triangles);
      if (!held) continue;
      const bool expected = *held;
      EXPECT_EQ(report.self_intersection, expected ? SelfIntersection::Found : SelfIntersection::None) << shared.id << " mesh " << m;
      ++compared;
      found += expected;
    }
  }
  EXPECT_GE(compared, 10);
  EXPECT_GE(found, 2);  // cow and horse pass through themselves
}

TEST(SelfIntersection, TheMeshReportTestsSolidsOnly) {
  const auto [bent_v, bent_t] = bumpy_sphere(16, 0.9, 3);
  ASSERT_TRUE(cgal_self_intersects(bent_v, bent_t));
  const MeshReport bent = analyze_mesh(bent_v, bent_t);
  ASSERT_TRUE(bent.closed && bent.consistently_oriented);
  EXPECT_EQ(bent.self_intersection, SelfIntersection::Found);
  const Scene sphere = make_uv_sphere(16, 32);
  EXPECT_EQ(sphere.meshes[0].report.self_intersection, SelfIntersection::None);
  std::vector<Triangle> open = sphere.triangles;
  open.pop_back();
  EXPECT_EQ(analyze_mesh(sphere.vertices, open).self_intersection, SelfIntersection::NotTested);
}

}  // namespace
}  // namespace sightline
