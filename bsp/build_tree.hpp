// Building the BSP tree of a scene (bsp/bsp_tree.hpp describes the tree).
//
// Each node's plane is the best of K candidates sampled from the node's fragments (the supporting
// planes of their triangles), scored on a sample of the fragments by 8 * splits + |front - back|.
// Candidates and samples come from a random stream seeded per node from the seed and the node's
// path, so the tree depends on the scene, K and the seed only — not on the thread count: large
// subtrees are built in parallel (TBB) and the nodes numbered canonically afterwards. Where a
// plane leaves (nearly) everything on one side, the set is tested for convexity and its hull
// faces placed as a chain at once (see TreeBuilder::peel).
#pragma once

#include <atomic>
#include <cstdint>

#include "bsp/bsp_tree.hpp"
#include "core/memory_budget.hpp"
#include <sightline/scene.hpp>

namespace sightline::bsp {

// Live counters a caller may poll (from another thread) to show progress, and a flag it may set
// to stop the build (which then throws Cancelled).
struct BuildProgress {
  std::atomic<std::uint64_t> placed{0};  // fragments settled in a node
  std::atomic<std::uint64_t> total{0};   // fragments so far (input triangles + splits)
  std::atomic<bool> cancel{false};
};

struct BuildOptions {
  BspBuildOptions parameters;
  BuildProgress* progress = nullptr;
  MemoryLedger* ledger = nullptr;  // counts the fragments as they are made (BudgetExceeded past it)
  // Place the hull faces and small caps of convex stretches as chains at once (TreeBuilder::peel):
  // the same kind of tree, without the n^2 of partitioning a convex set once per plane. Off only
  // to measure the plain auto-partition beside it (bench/bsp_bench.cpp).
  bool peel_convex = true;
};

// Builds the tree on the threads of the current TBB arena. Throws Cancelled when
// options.progress->cancel is set, Error(InvalidArgument, scene file, ...) when K is 0 or the
// scene has kMaxTriangles triangles or more, and Error(BudgetExceeded, scene file, ...) when the
// fragments exceed max_fragment_ratio * usable triangles + 10000 (a fragment explosion) or the
// ledger's budget.
Tree build_tree(const Scene& scene, const BuildOptions& options);

}  // namespace sightline::bsp
