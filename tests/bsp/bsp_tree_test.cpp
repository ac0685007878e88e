// The float eye filters of nodes and triangles (attach_scene_planes) against the exact orient3d: on ordinary
// triangles and on near-collinear slivers, whose double normal is mostly rounding error, it never
// disagrees with the exact side, and it decides almost every eye without the exact test.
#include <gtest/gtest.h>

#include <random>

#include "bsp/bsp_tree.hpp"
#include "bsp/traversal.hpp"
#include "core/exact_predicates.hpp"
#include "tests/bsp/chain_tree.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::bsp {
namespace {

// Triangles meant to be collinear (p, p + 0.1 d, p + 0.05 d): rounding leaves most of them slivers
// a few ulps wide, with exact normals in arbitrary directions. Exactly collinear ones are skipped.
Scene rounded_collinear_slivers(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  while (static_cast<int>(t.size()) < count) {
    const glm::dvec3 p{unit(rng), unit(rng), 0.5 * unit(rng)}, d{unit(rng), unit(rng), unit(rng)};
    const glm::dvec3 b = p + 0.1 * d, c = p + 0.05 * d;
    if (collinear(p, b, c)) continue;
    const auto first = static_cast<std::uint32_t>(v.size());
    v.insert(v.end(), {p, b, c});
    t.push_back({first, first + 1, first + 2});
  }
  return testing::scene_from_triangles(v, t);
}

// Eyes at random, some far, some within a few ulps of a plane (where only the exact test can tell).
void expect_filter_agrees_with_orient3d(const Scene& scene, double max_exact_share, std::mt19937& rng) {
  const Tree tree = testing::chain_of_nodes(scene);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  TraversalStats far_stats, near_stats;
  for (std::uint32_t n = 0; n < tree.nodes.size(); ++n) {
    const PlanePoints& p = tree.node_planes[n].points;
    for (int k = 0; k < 4; ++k) {
      const glm::dvec3 far{3.0 * unit(rng), 3.0 * unit(rng), 3.0 + unit(rng)};
      const glm::dvec3 near = p[0] + 0.5 * (unit(rng) + 1.0) * (p[1] - p[0]) + 0.5 * (unit(rng) + 1.0) * (p[2] - p[0]);
      for (const auto& [eye, stats] : {std::pair{far, &far_stats}, std::pair{near, &near_stats}}) {
        const int exact = orient3d(p[0], p[1], p[2], eye);
        const double l1 = std::abs(eye.x) + std::abs(eye.y) + std::abs(eye.z);
        ASSERT_EQ(eye_side(tree, n, ViewPoint(eye), l1, *stats), exact >= 0 ? 1 : -1)
            << "node " << n << " eye " << eye.x << " " << eye.y << " " << eye.z;
        TraversalStats unused;  // the triangle's own filter (node n splits by triangle n)
        ASSERT_EQ(triangle_eye_side(scene, tree, n, ViewPoint(eye), l1, unused), exact >= 0 ? 1 : -1);
      }
    }
  }
  EXPECT_LE(static_cast<double>(far_stats.predicates.exact), max_exact_share * static_cast<double>(far_stats.predicates.calls));
  EXPECT_GT(near_stats.predicates.exact, 0u);  // the near eyes do reach the exact test
}

TEST(BspTree, EyeFilterAgreesWithTheExactSideOnOrdinaryTriangles) {
  const Scene scene = testing::seeded_soup(11, 2000, "ordinary", "soup", [](int, auto& unit, auto&) {
    return std::array<glm::dvec3, 3>{glm::dvec3{unit(), unit(), unit()}, glm::dvec3{unit(), unit(), unit()},
                                     glm::dvec3{unit(), unit(), unit()}};
  });
  std::mt19937 rng(11);  // the eyes
  expect_filter_agrees_with_orient3d(scene, 0.001, rng);
}

// Before the exact normal, every sliver's filter had an infinite slack: all its eye tests went exact.
TEST(BspTree, EyeFilterOfNearCollinearSliversIsAsTightAsAnyPlanes) {
  std::mt19937 rng(12);
  expect_filter_agrees_with_orient3d(rounded_collinear_slivers(2000, rng), 0.01, rng);
}

}  // namespace
}  // namespace sightline::bsp
