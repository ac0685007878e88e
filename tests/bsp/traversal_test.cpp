// Traversal order against an exact oracle: from any eye, back to front never draws a fragment
// after one that it occludes (an exact pairwise test with CGAL's exact-constructions kernel), front
// to back is its reverse, an eye exactly on a plane is handled, and a very deep tree is walked
// without recursion.
#include <gtest/gtest.h>

#include <random>

#include "bsp/build_tree.hpp"
#include "bsp/traversal.hpp"
#include "tests/bsp/chain_tree.hpp"
#include "tests/bsp/exact_oracle.hpp"
#include "tests/bsp/stress_scenes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::bsp {
namespace {

using testing::EPoint;
using testing::K;
using Vec = K::Vector_3;

// True when some open set of rays from the eye meets the interior of f before the interior of g.
// The rays through both polygons form the cone cut out by the planes through the eye and each
// edge; if that cone has an interior, the sum of its extreme rays lies in it, and since the two
// fragments do not cross, one of them is in front along every ray of the cone: compare there.
bool occludes(const std::vector<EPoint>& f, const std::vector<EPoint>& g, const EPoint& eye) {
  for (const auto* p : {&f, &g})
    if (CGAL::coplanar((*p)[0], (*p)[1], (*p)[2], eye)) return false;  // seen edge-on: no area
  // Quick exact answers: f beyond g's plane (or in it), or g before f's plane, seen from the eye.
  const auto all_on = [&](const std::vector<EPoint>& plane, const std::vector<EPoint>& points, bool eye_side) {
    const CGAL::Orientation e = CGAL::orientation(plane[0], plane[1], plane[2], eye);
    return std::all_of(points.begin(), points.end(), [&](const EPoint& v) {
      const CGAL::Orientation o = CGAL::orientation(plane[0], plane[1], plane[2], v);
      return o == CGAL::COPLANAR || (o == e) == eye_side;
    });
  };
  if (all_on(g, f, false) || all_on(f, g, true)) return false;
  std::vector<Vec> normals;
  for (const auto* p : {&f, &g}) {
    Vec inside(CGAL::NULL_VECTOR);
    for (const EPoint& v : *p) inside = inside + (v - eye);
    for (std::size_t k = 0; k < p->size(); ++k) {
      Vec n = CGAL::cross_product((*p)[k] - eye, (*p)[(k + 1) % p->size()] - eye);
      normals.push_back(n * inside < 0 ? -n : n);
    }
  }
  const auto feasible = [&](const Vec& d, bool strict) {
    return std::all_of(normals.begin(), normals.end(), [&](const Vec& n) { return strict ? n * d > 0 : n * d >= 0; });
  };
  Vec sum(CGAL::NULL_VECTOR);
  for (std::size_t i = 0; i < normals.size(); ++i)
    for (std::size_t j = i + 1; j < normals.size(); ++j) {
      const Vec d = CGAL::cross_product(normals[i], normals[j]);
      if (d == CGAL::NULL_VECTOR) continue;
      if (feasible(d, false)) sum = sum + d;
      if (feasible(-d, false)) sum = sum - d;
    }
  if (sum == CGAL::NULL_VECTOR || !feasible(sum, true)) return false;
  const auto distance = [&](const std::vector<EPoint>& p) {
    const Vec n = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
    return (n * (p[0] - eye)) / (n * sum);
  };
  return distance(f) < distance(g);
}

// A cone around the directions from the eye to a fragment, in double: used only to skip pairs
// whose cones are far apart (by a margin much larger than any rounding here).
struct DirectionCone {
  glm::dvec3 axis{0.0};
  double half_angle = 0.0;
};

DirectionCone direction_cone(const std::vector<EPoint>& polygon, const glm::dvec3& eye) {
  std::vector<glm::dvec3> directions;
  glm::dvec3 sum(0.0);
  for (const EPoint& v : polygon) {
    directions.push_back(glm::normalize(glm::dvec3(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())) - eye));
    sum += directions.back();
  }
  DirectionCone cone;
  if (glm::length(sum) < 1e-3) return {sum, 4.0};  // wraps around the eye: overlaps everything
  cone.axis = glm::normalize(sum);
  for (const glm::dvec3& d : directions) cone.half_angle = std::max(cone.half_angle, std::acos(std::clamp(glm::dot(d, cone.axis), -1.0, 1.0)));
  return cone;
}

bool cones_apart(const DirectionCone& a, const DirectionCone& b) {
  if (a.half_angle > 3.0 || b.half_angle > 3.0) return false;
  return std::acos(std::clamp(glm::dot(a.axis, b.axis), -1.0, 1.0)) > a.half_angle + b.half_angle + 1e-6;
}

// Every pair in back-to-front order: the earlier one never occludes the later one.
void expect_painter_order(const Scene& scene, const Tree& tree, const glm::dvec3& eye, const std::string& what) {
  TraversalStats stats;
  const std::vector<std::uint32_t> order = fragment_order(tree, eye, VisitOrder::BackToFront, nullptr, stats);
  ASSERT_EQ(order.size(), tree.fragments.size()) << what;
  std::vector<std::vector<EPoint>> vertices;
  std::vector<DirectionCone> cones;
  for (const std::uint32_t f : order) {
    vertices.push_back(testing::exact_vertices(scene, tree, tree.fragments[f]));
    cones.push_back(direction_cone(vertices.back(), eye));
  }
  const EPoint e = testing::exact_point(eye);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j)
      if (!cones_apart(cones[i], cones[j]) && occludes(vertices[i], vertices[j], e)) {
        if (bad++ == 0) ADD_FAILURE() << what << ": fragment " << order[i] << " is drawn before fragment " << order[j] << " which it occludes";
      }
  EXPECT_EQ(bad, 0u) << what;
  // Front to back is exactly the reverse.
  std::vector<std::uint32_t> reverse = fragment_order(tree, eye, VisitOrder::FrontToBack, nullptr, stats);
  std::reverse(reverse.begin(), reverse.end());
  EXPECT_EQ(reverse, order) << what;
}

std::vector<Scene> small_scenes() {
  std::vector<Scene> scenes = testing::stress_scenes();
  for (const unsigned seed : {21u, 22u, 23u}) scenes.push_back(testing::random_soup(seed, 18));
  return scenes;
}

TEST(Traversal, BackToFrontNeverDrawsAFragmentAfterOneItOccludes) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const Scene& scene : small_scenes()) {
    const Tree tree = build_tree(scene, {});
    const glm::dvec3 centre = scene.bounds.center();
    const double size = scene.bounds.diagonal();
    for (int k = 0; k < 4 * testing::test_scale(); ++k) {
      // Outside the scene, and inside it (among the fragments).
      const glm::dvec3 direction = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)) + glm::dvec3(1e-3));
      const double distance = (k % 2 == 0 ? 1.5 : 0.2) * size;
      expect_painter_order(scene, tree, centre + distance * direction, scene.source.string() + " eye " + std::to_string(k));
    }
  }
}

// The oracle is not vacuous: drawing front to back instead is caught on every scene.
TEST(Traversal, TheOcclusionOracleCatchesAReversedOrder) {
  for (const Scene& scene : small_scenes()) {
    const Tree tree = build_tree(scene, {});
    const glm::dvec3 eye = scene.bounds.center() + scene.bounds.diagonal() * glm::dvec3(0.9, 0.7, 0.5);
    TraversalStats stats;
    const std::vector<std::uint32_t> order = fragment_order(tree, eye, VisitOrder::FrontToBack, nullptr, stats);
    std::vector<std::vector<EPoint>> vertices;
    for (const std::uint32_t f : order) vertices.push_back(testing::exact_vertices(scene, tree, tree.fragments[f]));
    bool caught = false;
    for (std::size_t i = 0; i < order.size() && !caught; ++i)
      for (std::size_t j = i + 1; j < order.size() && !caught; ++j)
        caught = occludes(vertices[i], vertices[j], testing::exact_point(eye));
    EXPECT_TRUE(caught) << scene.source;
  }
}

TEST(Traversal, EyeExactlyOnSplittingPlanesGivesAValidOrder) {
  for (const Scene& scene : small_scenes()) {
    const Tree tree = build_tree(scene, {});
    // A vertex of the root's splitter lies on its plane (and on those of its neighbours).
    const glm::dvec3 eye = scene.vertices[scene.triangles[tree.nodes[0].splitter][0]];
    TraversalStats stats;
    fragment_order(tree, eye, VisitOrder::BackToFront, nullptr, stats);
    EXPECT_GT(stats.eye_on_plane, 0u) << scene.source;
    expect_painter_order(scene, tree, eye, scene.source.string() + " eye on a plane");
  }
}

// The sweep gives exactly the depth-first order, culled subtrees included: checked against a plain
// depth-first walk over the stored nodes with orient3d and the frustum test on every box.
std::vector<std::uint32_t> depth_first_order(const Tree& tree, const glm::dvec3& eye, VisitOrder order,
                                             const ViewFrustum* frustum) {
  std::vector<std::uint32_t> result;
  std::vector<std::pair<std::uint32_t, bool>> stack{{0, false}};  // (node, emit)
  while (!stack.empty()) {
    const auto [n, emit] = stack.back();
    stack.pop_back();
    const Node& node = tree.nodes[n];
    if (emit) {
      for (std::uint32_t k = 0; k < node.fragment_count; ++k)
        result.push_back(order == VisitOrder::BackToFront ? node.first_fragment + node.fragment_count - 1 - k
                                                          : node.first_fragment + k);
      continue;
    }
    if (frustum && box_outside_frustum(*frustum, node.lo, node.hi)) continue;
    const PlanePoints p = tree.node_planes[n].points;
    const bool in_front = orient3d(p[0], p[1], p[2], eye) >= 0;
    const std::uint32_t near = node.child[in_front ? 1 : 0], far = node.child[in_front ? 0 : 1];
    const std::uint32_t first = order == VisitOrder::BackToFront ? far : near;
    const std::uint32_t last = order == VisitOrder::BackToFront ? near : far;
    if (last != kNone) stack.push_back({last, false});
    stack.push_back({n, true});
    if (first != kNone) stack.push_back({first, false});
  }
  return result;
}

TEST(Traversal, SweepGivesTheDepthFirstOrderWithAndWithoutCulling) {
  const Scene scene = testing::random_soup(31, 400);
  const Tree tree = build_tree(scene, {});
  for (unsigned k = 0; k < 8; ++k) {
    const Camera camera = testing::random_camera(k, 64, 48);
    const ViewFrustum frustum = make_view_frustum(camera);
    for (const VisitOrder order : {VisitOrder::BackToFront, VisitOrder::FrontToBack}) {
      TraversalStats stats;
      EXPECT_EQ(fragment_order(tree, camera.eye, order, nullptr, stats), depth_first_order(tree, camera.eye, order, nullptr));
      EXPECT_EQ(fragment_order(tree, camera.eye, order, &frustum, stats), depth_first_order(tree, camera.eye, order, &frustum));
    }
  }
}

TEST(Traversal, VisitsEveryFragmentOnceAndCountsPredicates) {
  const Scene scene = testing::shared_edges_scene();
  const Tree tree = build_tree(scene, {});
  TraversalStats stats;
  std::vector<std::uint32_t> order = fragment_order(tree, glm::dvec3(5, 4, 3), VisitOrder::BackToFront, nullptr, stats);
  std::sort(order.begin(), order.end());
  for (std::uint32_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
  EXPECT_EQ(stats.nodes_visited, tree.nodes.size());
  EXPECT_EQ(stats.predicates.calls, tree.nodes.size());
  EXPECT_EQ(stats.fragments_visited, tree.fragments.size());
}

// A stack of 200000 parallel triangles, chained by hand into a tree 200000 nodes deep: a recursive
// walk would overflow the stack; this one visits them far to near.
TEST(Traversal, DeepTreeNeedsNoRecursion) {
  constexpr std::uint32_t kDepth = 200000;
  Scene scene;
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (std::uint32_t i = 0; i < kDepth; ++i) {
    const double z = i;
    v.insert(v.end(), {{0, 0, z}, {1, 0, z}, {0, 1, z}});
    t.push_back({3 * i, 3 * i + 1, 3 * i + 2});
  }
  testing::append_mesh(scene, v, t);
  const Tree tree = testing::chain_of_nodes(scene);  // the rest is in front (higher z)
  TraversalStats stats;
  const std::vector<std::uint32_t> order = fragment_order(tree, glm::dvec3(0.2, 0.2, -1.0), VisitOrder::BackToFront, nullptr, stats);
  ASSERT_EQ(order.size(), kDepth);
  EXPECT_EQ(order.front(), kDepth - 1);  // farthest from an eye below the stack
  EXPECT_EQ(order.back(), 0u);
}

}  // namespace
}  // namespace sightline::bsp
