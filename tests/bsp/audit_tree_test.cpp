// audit_tree (the exact audit `sightline stress` reports) finds nothing wrong in trees the builder
// makes on the stress set, and finds what is planted: a swapped pair of children puts the
// fragments of both subtrees on the wrong side of their parent's plane.
#include "bsp/audit_tree.hpp"

#include <gtest/gtest.h>

#include <utility>

#include "bsp/build_tree.hpp"
#include "tests/bsp/stress_scenes.hpp"

namespace sightline::bsp {
namespace {

TEST(AuditTree, BuiltTreesOfTheStressSetAreExact) {
  for (const Scene& scene : testing::stress_scenes()) {
    const Tree tree = build_tree(scene, {});
    const TreeAudit audit = audit_tree(scene, tree);
    EXPECT_TRUE(audit.exact()) << scene.source << ": " << audit.first_violation;
    EXPECT_EQ(audit.fragments, tree.fragments.size()) << scene.source;
    EXPECT_GE(audit.side_tests, 3 * tree.fragments.size()) << scene.source;
  }
}

TEST(AuditTree, SwappedChildrenAreOnTheWrongSide) {
  const Scene scene = testing::random_soup(11, 24);
  Tree tree = build_tree(scene, {});
  // The first node with two children that hold fragments strictly off its plane.
  bool planted = false;
  for (Node& node : tree.nodes)
    if (node.child[0] != kNone && node.child[1] != kNone) {
      std::swap(node.child[0], node.child[1]);
      planted = true;
      break;
    }
  ASSERT_TRUE(planted);
  const TreeAudit audit = audit_tree(scene, tree);
  EXPECT_FALSE(audit.exact());
  EXPECT_GT(audit.wrong_side, 0u);
  EXPECT_NE(audit.first_violation.find("wrong side"), std::string::npos) << audit.first_violation;
}

TEST(AuditTree, AFragmentInNoNodeIsReported) {
  const Scene scene = testing::random_soup(11, 24);
  Tree tree = build_tree(scene, {});
  ASSERT_FALSE(tree.nodes.empty());
  Node& node = tree.nodes.back();  // every node holds at least its splitter's fragment
  ASSERT_GT(node.fragment_count, 0u);
  --node.fragment_count;
  EXPECT_EQ(audit_tree(scene, tree).unplaced, 1u);
}

}  // namespace
}  // namespace sightline::bsp
