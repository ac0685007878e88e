// The last stage of a build: canonical numbering and bounds. Nodes are numbered in preorder
// (node, back subtree, front subtree); each node's coplanar fragments are ordered by primitive id,
// then by lineage (back before front at the first cut where two lineages part); lineage steps and
// chords are numbered in order of first use. Nothing here depends on how the build was scheduled.
#include <algorithm>
#include <limits>

#include "bsp/build_fragment_p.hpp"
#include "core/invariant.hpp"
#include "mesh/scene_hash.hpp"

namespace sightline::bsp::detail {
namespace {

float round_down(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float round_up(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

// The sides taken at each cut of a fragment's lineage, first cut first.
std::vector<bool> lineage_sides(const BuildPools& pools, std::uint32_t step) {
  std::vector<bool> sides;
  for (; step != kNone; step = pools.steps[step].parent) sides.push_back(pools.steps[step].front);
  std::reverse(sides.begin(), sides.end());
  return sides;
}

void sort_coplanar(const BuildPools& pools, std::vector<std::uint32_t>& list) {
  if (list.size() < 2) return;
  std::sort(list.begin(), list.end(), [&](std::uint32_t a, std::uint32_t b) {
    const BuildFragment &fa = pools.fragments[a], &fb = pools.fragments[b];
    if (fa.triangle != fb.triangle) return fa.triangle < fb.triangle;
    return lineage_sides(pools, fa.lineage) < lineage_sides(pools, fb.lineage);
  });
}

// Appends the fragment and the steps of its lineage not yet numbered (root first, so every
// step's parent gets the smaller number).
void append_fragment(const BuildPools& pools, const BuildFragment& f, std::vector<std::uint32_t>& step_map,
                     std::vector<std::uint32_t>& chord_map, std::vector<std::uint32_t>& chain, Tree& tree) {
  chain.clear();
  for (std::uint32_t s = f.lineage; s != kNone && step_map[s] == kNone; s = pools.steps[s].parent) chain.push_back(s);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    LineageStep step = pools.steps[*it];
    step.parent = step.parent == kNone ? kNone : step_map[step.parent];
    if (chord_map[step.chord] == kNone) {
      chord_map[step.chord] = static_cast<std::uint32_t>(tree.chords.size());
      tree.chords.push_back(pools.chords[step.chord]);
    }
    step.chord = chord_map[step.chord];
    step_map[*it] = static_cast<std::uint32_t>(tree.lineage.size());
    tree.lineage.push_back(step);
  }
  Fragment out;
  out.triangle = f.triangle;
  out.first_corner = static_cast<std::uint32_t>(tree.corners.size());
  out.corner_count = static_cast<std::uint32_t>(f.corners.size());
  out.lineage = f.lineage == kNone ? kNone : step_map[f.lineage];
  for (const BuildCorner& c : f.corners) tree.corners.push_back({c.point, c.radius, c.edge});
  tree.fragments.push_back(out);
}

// Bounds of every subtree, children before parents (preorder numbers grow downwards).
void compute_bounds(Tree& tree) {
  std::vector<Bounds> bounds(tree.nodes.size());
  for (std::size_t i = tree.nodes.size(); i-- > 0;) {
    const Node& node = tree.nodes[i];
    for (std::uint32_t f = node.first_fragment; f < node.first_fragment + node.fragment_count; ++f) {
      const Fragment& fragment = tree.fragments[f];
      for (std::uint32_t c = fragment.first_corner; c < fragment.first_corner + fragment.corner_count; ++c) {
        const FragmentCorner& corner = tree.corners[c];
        const glm::dvec3 r(static_cast<double>(corner.radius));
        bounds[i].extend(corner.point - r);
        bounds[i].extend(corner.point + r);
      }
    }
    for (const std::uint32_t child : node.child)
      if (child != kNone) bounds[i].extend(bounds[child]);
  }
  for (std::size_t i = 0; i < tree.nodes.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      tree.nodes[i].lo[a] = round_down(bounds[i].min[a]);
      tree.nodes[i].hi[a] = round_up(bounds[i].max[a]);
    }
}

}  // namespace

Tree finalize_tree(const Scene& scene, BuildPools& pools, BspBuildStats stats) {
  Tree tree;
  tree.scene_hash = scene_content_hash(scene);
  if (pools.root != kNone) {
    // Preorder numbering with an explicit stack (no recursion depth limit).
    std::vector<std::uint32_t> order, number(pools.nodes.size(), kNone), stack{pools.root};
    order.reserve(pools.nodes.size());
    while (!stack.empty()) {
      const std::uint32_t b = stack.back();
      stack.pop_back();
      number[b] = static_cast<std::uint32_t>(order.size());
      order.push_back(b);
      for (const std::uint32_t side : {1u, 0u})  // front pushed first, so back comes out first
        if (pools.nodes[b].child[side] != kNone) stack.push_back(pools.nodes[b].child[side]);
    }

    // Nodes and their fragments in that order.
    std::size_t fragment_total = 0, corner_total = 0;
    for (const BuildNode& built : pools.nodes)
      for (const std::uint32_t f : built.coplanar) {
        ++fragment_total;
        corner_total += pools.fragments[f].corners.size();
      }
    tree.nodes.reserve(order.size());
    tree.fragments.reserve(fragment_total);
    tree.corners.reserve(corner_total);
    tree.lineage.reserve(pools.steps.size());
    tree.chords.reserve(pools.chords.size());
    std::vector<std::uint32_t> step_map(pools.steps.size(), kNone), chord_map(pools.chords.size(), kNone), chain;
    double depth_sum = 0.0;
    for (const std::uint32_t b : order) {
      BuildNode& built = pools.nodes[b];
      sort_coplanar(pools, built.coplanar);
      SL_CHECK(!built.coplanar.empty());
      Node node;
      node.splitter = built.splitter;
      for (int side = 0; side < 2; ++side) node.child[side] = built.child[side] == kNone ? kNone : number[built.child[side]];
      node.first_fragment = static_cast<std::uint32_t>(tree.fragments.size());
      node.fragment_count = static_cast<std::uint32_t>(built.coplanar.size());
      for (const std::uint32_t f : built.coplanar) append_fragment(pools, pools.fragments[f], step_map, chord_map, chain, tree);
      tree.nodes.push_back(node);
      stats.max_depth = std::max<std::uint64_t>(stats.max_depth, built.depth);
      depth_sum += static_cast<double>(built.depth) * static_cast<double>(built.coplanar.size());
    }
    compute_bounds(tree);
    stats.mean_depth = tree.fragments.empty() ? 0.0 : depth_sum / static_cast<double>(tree.fragments.size());
  }
  stats.nodes = tree.nodes.size();
  stats.fragments = tree.fragments.size();
  tree.stats = stats;
  attach_scene_planes(tree, scene);
  return tree;
}

}  // namespace sightline::bsp::detail
