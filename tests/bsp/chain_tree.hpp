// A hand-made tree for tests that read one node at a time: node i split by triangle i, holding
// fragment i (the whole triangle), with node i + 1 as its front child.
#pragma once

#include "bsp/bsp_tree.hpp"

namespace sightline::testing {

inline bsp::Tree chain_of_nodes(const Scene& scene) {
  using namespace bsp;
  Tree tree;
  for (std::uint32_t i = 0; i < scene.triangles.size(); ++i) {
    Node node;
    node.splitter = i;
    node.child[1] = i + 1 < scene.triangles.size() ? i + 1 : kNone;
    node.first_fragment = i;
    node.fragment_count = 1;
    tree.nodes.push_back(node);
    Fragment f;
    f.triangle = i;
    tree.fragments.push_back(f);
  }
  attach_scene_planes(tree, scene);
  return tree;
}

}  // namespace sightline::testing
