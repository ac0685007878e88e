// ConvexHull::support against brute force: a triangle's plane supports the hull of a point set exactly
// when every point is on one side of it or on it (exact orient3d over all points), and two
// triangles share a group exactly when they share a plane.
#include <gtest/gtest.h>

#include <random>

#include "bsp/hull_support.hpp"
#include "core/exact_predicates.hpp"

namespace sightline::bsp {
namespace {

using Tri = std::array<glm::dvec3, 3>;

// +1 / -1: every point in front of / behind the plane (or on it); 0: points on both sides.
int brute_force_side(const std::vector<glm::dvec3>& points, const Tri& t) {
  bool front = false, back = false;
  for (const glm::dvec3& p : points) {
    const int s = orient3d(t[0], t[1], t[2], p);
    front |= s > 0;
    back |= s < 0;
  }
  return front && back ? 0 : front ? +1 : -1;
}

bool coplanar(const Tri& a, const Tri& b) {
  return orient3d(a[0], a[1], a[2], b[0]) == 0 && orient3d(a[0], a[1], a[2], b[1]) == 0 &&
         orient3d(a[0], a[1], a[2], b[2]) == 0;
}

std::vector<HullSupport> supports(const std::vector<glm::dvec3>& points, const std::vector<Tri>& triangles) {
  const ConvexHull hull(points);
  std::vector<HullSupport> result;
  for (const Tri& t : triangles) result.push_back(hull.support(t));
  return result;
}

// Every claim is true; triangles made of hull vertices only are all found; groups are planes.
void expect_matches_brute_force(const std::vector<glm::dvec3>& points, const std::vector<Tri>& triangles,
                                const std::vector<bool>& of_hull_vertices, const std::string& what) {
  const std::vector<HullSupport> result = supports(points, triangles);
  ASSERT_EQ(result.size(), triangles.size());
  std::size_t found = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (collinear(triangles[i][0], triangles[i][1], triangles[i][2])) {
      EXPECT_EQ(result[i].group, HullSupport::kNotOnHull) << what << " degenerate triangle " << i;
      continue;
    }
    const int truth = brute_force_side(points, triangles[i]);
    if (result[i].group != HullSupport::kNotOnHull) {
      ++found;
      EXPECT_EQ(result[i].rest_side, truth) << what << " triangle " << i;
    } else if (of_hull_vertices[i]) {
      EXPECT_EQ(truth, 0) << what << " triangle " << i << " supports the hull but was not found";
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (result[i].group != HullSupport::kNotOnHull && result[j].group != HullSupport::kNotOnHull) {
        EXPECT_EQ(result[i].group == result[j].group, coplanar(triangles[i], triangles[j])) << what << " " << i << ", " << j;
      }
    }
  }
  EXPECT_GT(found, 0u) << what;
}

// Every triangle of three distinct points, in both windings, and whether all three are among
// the first `extreme` points (hull vertices by construction).
struct Triples {
  std::vector<Tri> triangles;
  std::vector<bool> of_extreme_points;
};
Triples all_triples(const std::vector<glm::dvec3>& p, std::size_t extreme) {
  Triples out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      for (std::size_t k = i + 1; k < p.size(); ++k)
        if (j != k) {
          out.triangles.push_back({p[i], p[j], p[k]});
          out.of_extreme_points.push_back(j < extreme && k < extreme && i < extreme);
        }
  return out;
}

TEST(HullSupport, RandomPointsOnASphereWithPointsInsideMatchBruteForce) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    std::vector<glm::dvec3> points;
    for (int i = 0; i < 10; ++i) points.push_back(glm::normalize(glm::dvec3(g(rng), g(rng), g(rng))));
    for (int i = 0; i < 4; ++i) points.push_back(0.3 * glm::dvec3(g(rng), g(rng), g(rng)) / 3.0);
    const Triples t = all_triples(points, 10);
    expect_matches_brute_force(points, t.triangles, t.of_extreme_points, "seed " + std::to_string(seed));
  }
}

// A cube's corners with its face centres and centre: coplanar hull faces of two triangles and
// more, points on faces that are no hull vertex, far from the origin too.
TEST(HullSupport, ACubeWithPointsOnItsFacesMatchesBruteForce) {
  for (const glm::dvec3 offset : {glm::dvec3(0.0), glm::dvec3(1e6, -1e6, 1e6)}) {
    std::vector<glm::dvec3> points;
    for (int i = 0; i < 8; ++i) points.push_back(offset + glm::dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
    for (int axis = 0; axis < 3; ++axis)
      for (const double side : {0.0, 1.0}) {
        glm::dvec3 c(0.5);
        c[axis] = side;
        points.push_back(offset + c);
      }
    points.push_back(offset + glm::dvec3(0.5));
    const Triples t = all_triples(points, 8);
    expect_matches_brute_force(points, t.triangles, t.of_extreme_points, "cube at " + std::to_string(offset.x));
  }
}

TEST(HullSupport, APlanarSetHasNoHullFace) {
  const std::vector<glm::dvec3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.3, 0}};
  const std::vector<Tri> triangles{{points[0], points[1], points[2]}, {points[1], points[3], points[2]}};
  for (const HullSupport& s : supports(points, triangles)) EXPECT_EQ(s.group, HullSupport::kNotOnHull);
  EXPECT_FALSE(ConvexHull(std::vector<glm::dvec3>{}).three_dimensional());
}

}  // namespace
}  // namespace sightline::bsp
