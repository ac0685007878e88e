// The build's claims checked with CGAL's exact-constructions kernel on the stress set: every
// fragment lies on the side of every ancestor plane the tree says, coplanar fragments lie in their
// node's plane, and each input triangle's fragments cover it exactly (equal area, no overlap,
// nothing outside). Plus determinism and the fragment-explosion guard.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "bsp/build_baseline.hpp"
#include "bsp/build_tree.hpp"
#include <sightline/error.hpp>
#include <sightline/scene.hpp>
#include "tests/bsp/exact_oracle.hpp"
#include "tests/bsp/stress_scenes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::bsp {
namespace {

using testing::EPlane;
using testing::EPoint;
using testing::K;

struct Ancestor {
  EPlane plane;
  CGAL::Oriented_side side;  // the side this subtree is on
};

// Violations of the tree's claims, counted, with the first one described.
struct Violations {
  std::size_t count = 0;
  std::string first;
  void add(const std::string& what) {
    if (count++ == 0) first = what;
  }
};

// Depth-first over the tree with the path of planes above each node (explicit stack): every
// vertex of a node's fragments in the node's plane and on the claimed side of every ancestor.
void check_claimed_sides(const Scene& scene, const Tree& tree, Violations& out) {
  struct Item {
    std::uint32_t node;
    std::vector<Ancestor> path;
  };
  std::vector<Item> stack{{0, {}}};
  std::size_t checked = 0;
  while (!stack.empty()) {
    Item item = std::move(stack.back());
    stack.pop_back();
    const Node& node = tree.nodes[item.node];
    const EPlane plane = testing::triangle_plane(scene, node.splitter);
    for (std::uint32_t f = node.first_fragment; f < node.first_fragment + node.fragment_count; ++f, ++checked) {
      std::vector<EPoint> vertices;
      try {
        vertices = testing::exact_vertices(scene, tree, tree.fragments[f]);
      } catch (const std::exception& e) {
        out.add("fragment " + std::to_string(f) + ": " + e.what());
        continue;
      }
      for (const EPoint& v : vertices) {
        if (plane.oriented_side(v) != CGAL::ON_ORIENTED_BOUNDARY) out.add("fragment " + std::to_string(f) + " off its node's plane");
        for (const Ancestor& a : item.path) {
          const CGAL::Oriented_side side = a.plane.oriented_side(v);
          if (side != a.side && side != CGAL::ON_ORIENTED_BOUNDARY)
            out.add("fragment " + std::to_string(f) + " of node " + std::to_string(item.node) + " on the wrong side of an ancestor");
        }
      }
    }
    for (int s = 0; s < 2; ++s) {
      if (node.child[s] == kNone) continue;
      if (node.child[s] <= item.node) out.add("node " + std::to_string(item.node) + ": child not in preorder");
      Item child{node.child[s], item.path};
      child.path.push_back({plane, s ? CGAL::ON_POSITIVE_SIDE : CGAL::ON_NEGATIVE_SIDE});
      stack.push_back(std::move(child));
    }
  }
  if (checked != tree.fragments.size()) out.add("some fragments are in no node");
}

// The plane through edge k of convex polygon a, perpendicular to its support plane, and the side
// of it a's interior is on.
std::pair<EPlane, CGAL::Oriented_side> edge_plane(const std::vector<EPoint>& a, std::size_t k, const EPlane& support) {
  const EPoint& p = a[k];
  const EPoint& q = a[(k + 1) % a.size()];
  const EPlane edge(p, q, p + support.orthogonal_vector());
  CGAL::Oriented_side inside = CGAL::ON_ORIENTED_BOUNDARY;
  for (const EPoint& v : a)
    if ((inside = edge.oriented_side(v)) != CGAL::ON_ORIENTED_BOUNDARY) break;
  return {edge, inside};
}

// True when some edge plane of a separates it from b (b on the other side or on the plane).
bool separated(const std::vector<EPoint>& a, const std::vector<EPoint>& b, const EPlane& support) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto [edge, inside] = edge_plane(a, k, support);
    if (std::all_of(b.begin(), b.end(), [&, &e = edge, in = inside](const EPoint& v) { return e.oriented_side(v) != in; }))
      return true;
  }
  return false;
}

// True when v lies strictly outside convex polygon a (in a's plane).
bool strictly_outside(const std::vector<EPoint>& a, const EPoint& v, const EPlane& support) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto [edge, inside] = edge_plane(a, k, support);
    const CGAL::Oriented_side side = edge.oriented_side(v);
    if (side != CGAL::ON_ORIENTED_BOUNDARY && side != inside) return true;
  }
  return false;
}

// Each input triangle's fragments: inside it, pairwise without overlap, areas adding up exactly;
// degenerate triangles have none.
void check_exact_cover(const Scene& scene, const Tree& tree, Violations& out) {
  std::vector<std::vector<std::uint32_t>> of_triangle(scene.triangles.size());
  for (std::uint32_t f = 0; f < tree.fragments.size(); ++f) of_triangle[tree.fragments[f].triangle].push_back(f);
  for (std::uint32_t t = 0; t < scene.triangles.size(); ++t) {
    const std::string name = "triangle " + std::to_string(t);
    const Triangle& tri = scene.triangles[t];
    const std::vector<EPoint> corners{testing::exact_point(scene.vertices[tri[0]]), testing::exact_point(scene.vertices[tri[1]]),
                                      testing::exact_point(scene.vertices[tri[2]])};
    if (CGAL::collinear(corners[0], corners[1], corners[2])) {
      if (!of_triangle[t].empty()) out.add(name + " is degenerate but has fragments");
      continue;
    }
    if (of_triangle[t].empty()) {
      out.add(name + " has no fragment");
      continue;
    }
    const int axis = testing::dominant_axis(scene, t);
    const EPlane support = testing::triangle_plane(scene, t);
    K::FT area = 0;
    std::vector<std::vector<EPoint>> pieces;
    try {
      for (const std::uint32_t f : of_triangle[t]) pieces.push_back(testing::exact_vertices(scene, tree, tree.fragments[f]));
    } catch (const std::exception& e) {
      out.add(name + ": " + e.what());
      continue;
    }
    for (const auto& piece : pieces) {
      area += testing::projected_area2(piece, axis);
      for (const EPoint& v : piece)
        if (support.oriented_side(v) != CGAL::ON_ORIENTED_BOUNDARY || strictly_outside(corners, v, support))
          out.add(name + ": a fragment leaves it");
    }
    if (area != testing::projected_area2(corners, axis)) out.add(name + ": the fragments' areas do not add up to its area");
    for (std::size_t i = 0; i < pieces.size(); ++i)
      for (std::size_t j = i + 1; j < pieces.size(); ++j)
        if (!separated(pieces[i], pieces[j], support) && !separated(pieces[j], pieces[i], support))
          out.add(name + ": two of its fragments overlap");
  }
}

TEST(BuildTree, StressSetFragmentsLieOnTheirClaimedSidesAndCoverEachTriangleExactly) {
  for (const Scene& scene : testing::stress_scenes())
    for (const std::uint32_t k : {1u, 5u}) {
      BuildOptions options;
      options.parameters.candidates = k;
      const Tree tree = build_tree(scene, options);
      const std::string what = scene.source.string() + " K=" + std::to_string(k);
      ASSERT_FALSE(tree.nodes.empty()) << what;
      EXPECT_GT(tree.stats.splits, 0u) << what << ": the stress scene should force cuts";
      Violations sides, cover;
      check_claimed_sides(scene, tree, sides);
      check_exact_cover(scene, tree, cover);
      EXPECT_EQ(sides.count, 0u) << what << ": " << sides.first;
      EXPECT_EQ(cover.count, 0u) << what << ": " << cover.first;
    }
}

// The same checks catch the plain-double baseline: they are not vacuous.
// Convex and nearly convex sets: the hull-face chain and what is built below it keep every claim.
TEST(BuildTree, ConvexSetsKeepTheirClaimsExact) {
  for (const Scene& scene : testing::convex_scenes()) {
    const Tree tree = build_tree(scene, {});
    Violations sides, cover;
    check_claimed_sides(scene, tree, sides);
    check_exact_cover(scene, tree, cover);
    EXPECT_EQ(sides.count, 0u) << scene.source << ": " << sides.first;
    EXPECT_EQ(cover.count, 0u) << scene.source << ": " << cover.first;
    // Rounding leaves some quads of a tessellated sphere a hair concave, and a few of those need cuts.
    if (scene.source.string().find("dented") == std::string::npos) {
      EXPECT_LE(tree.fragments.size(), scene.triangles.size() * 101 / 100) << scene.source << ": " << tree.stats.splits << " splits";
    }
  }
}

// Partitioning the rest again below every plane of a convex set costs about n^2 / 2 side tests
// (2.4 million here; 0.9 million before caps were peeled too); placing its hull faces and caps at
// once costs a few per triangle.
TEST(BuildTree, AConvexSetIsNotPartitionedOncePerPlane) {
  for (const bool inside_out : {false, true}) {
    const Scene scene = testing::reshaped(make_uv_sphere(24, 48), "sphere", [](const glm::dvec3& p) { return p; }, inside_out);
    const Tree tree = build_tree(scene, {});
    const std::uint64_t n = scene.triangles.size();
    EXPECT_LE(tree.stats.splits, n / 100);
    EXPECT_LT(tree.stats.predicates.calls, 20 * n) << (inside_out ? "inside out" : "outside") << ": " << tree.stats.predicates.calls << " side tests for " << n << " triangles, " << tree.stats.splits << " splits";
  }
}

TEST(BuildTree, PlainDoubleBaselineBreaksTheseClaimsOnTheStressSet) {
  std::size_t violations = 0;
  for (const Scene& scene : testing::stress_scenes()) {
    const Tree tree = build_tree_plain_double(scene, {});
    Violations sides, cover;
    check_claimed_sides(scene, tree, sides);
    check_exact_cover(scene, tree, cover);
    violations += sides.count + cover.count;
  }
  EXPECT_GT(violations, 0u);
}

TEST(BuildTree, StressSetNeedsTheExactFallbackSometimes) {
  std::uint64_t exact = 0;
  for (const Scene& scene : testing::stress_scenes()) {
    const Tree tree = build_tree(scene, {});
    EXPECT_LE(tree.stats.predicates.exact, tree.stats.predicates.calls);
    exact += tree.stats.predicates.exact;
  }
  EXPECT_GT(exact, 0u) << "near-coplanar and on-plane vertices defeat the floating-point filter";
}

bool same_tree(const Tree& a, const Tree& b) {
  const auto nodes_equal = [](const Node& x, const Node& y) {
    return x.splitter == y.splitter && x.child == y.child && x.first_fragment == y.first_fragment &&
           x.fragment_count == y.fragment_count && x.lo == y.lo && x.hi == y.hi;
  };
  const auto fragments_equal = [](const Fragment& x, const Fragment& y) {
    return x.triangle == y.triangle && x.first_corner == y.first_corner && x.corner_count == y.corner_count &&
           x.lineage == y.lineage;
  };
  const auto corners_equal = [](const FragmentCorner& x, const FragmentCorner& y) {
    return x.point == y.point && x.radius == y.radius && x.edge == y.edge;
  };
  const auto steps_equal = [](const LineageStep& x, const LineageStep& y) {
    return x.parent == y.parent && x.chord == y.chord && x.front == y.front;
  };
  const auto chords_equal = [](const Chord& x, const Chord& y) {
    return x.splitter == y.splitter && x.point == y.point && x.direction == y.direction;
  };
  return std::equal(a.nodes.begin(), a.nodes.end(), b.nodes.begin(), b.nodes.end(), nodes_equal) &&
         std::equal(a.fragments.begin(), a.fragments.end(), b.fragments.begin(), b.fragments.end(), fragments_equal) &&
         std::equal(a.corners.begin(), a.corners.end(), b.corners.begin(), b.corners.end(), corners_equal) &&
         std::equal(a.lineage.begin(), a.lineage.end(), b.lineage.begin(), b.lineage.end(), steps_equal) &&
         std::equal(a.chords.begin(), a.chords.end(), b.chords.begin(), b.chords.end(), chords_equal) &&
         a.stats.predicates.calls == b.stats.predicates.calls && a.stats.splits == b.stats.splits;
}

Tree build_with_threads(const Scene& scene, const BuildOptions& options, std::size_t threads) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  return build_tree(scene, options);
}

TEST(BuildTree, SameTreeForASeedAtOneAndTwoThreads) {
  // Big enough that subtrees are built by parallel tasks (2048 fragments and more).
  for (const Scene& scene : {load_scene(testing::data_dir() / "default" / "scene.json"), testing::random_soup(5, 500)}) {
    BuildOptions options;
    options.parameters.seed = 42;
    const Tree one = build_with_threads(scene, options, 1);
    const Tree two = build_with_threads(scene, options, 2);
    EXPECT_EQ(one.stats.threads, 1u);
    EXPECT_TRUE(same_tree(one, two)) << scene.source;
    options.parameters.seed = 43;
    EXPECT_FALSE(same_tree(one, build_with_threads(scene, options, 2))) << "the seed should matter";
  }
}

TEST(BuildTree, FragmentExplosionEndsWithAClearError) {
  // 3000 random interpenetrating triangles split far beyond a ratio of 1.01 (+ 10000 slack).
  const Scene scene = testing::random_soup(3, 3000);
  BuildOptions options;
  options.parameters.max_fragment_ratio = 1.01;
  try {
    build_tree(scene, options);
    FAIL() << "expected a fragment explosion";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fragment explosion"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("random-soup-3"), std::string::npos) << e.what();
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded);
  }
}

TEST(BuildTree, ZeroCandidatesIsAnError) {
  BuildOptions options;
  options.parameters.candidates = 0;
  EXPECT_THROW(build_tree(testing::random_soup(1, 10), options), Error);
}

TEST(BuildTree, DegenerateTrianglesAreLeftOutAndCounted) {
  Scene scene = testing::scene_from_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}},
                                              {{0, 1, 2}, {3, 4, 5}, {0, 0, 1}});
  const Tree tree = build_tree(scene, {});
  EXPECT_EQ(tree.stats.degenerate_triangles, 2u);
  EXPECT_EQ(tree.fragments.size(), 1u);
  EXPECT_EQ(tree.fragments[0].triangle, 0u);
}

TEST(BuildTree, CoplanarFragmentsAreOrderedByPrimitiveId) {
  for (const Scene& scene : testing::stress_scenes()) {
    const Tree tree = build_tree(scene, {});
    for (const Node& node : tree.nodes)
      for (std::uint32_t f = node.first_fragment + 1; f < node.first_fragment + node.fragment_count; ++f)
        EXPECT_LE(tree.fragments[f - 1].triangle, tree.fragments[f].triangle) << scene.source;
  }
}

}  // namespace
}  // namespace sightline::bsp
