// The engine's own way to build a BSP tree: counted in the ledger of the call that needs the tree
// (a render that builds it on first use), not in one of its own, with the progress reported.
#pragma once

#include <sightline/bsp.hpp>

#include "core/memory_budget.hpp"

namespace sightline::bsp {
struct Tree;
}

namespace sightline::engine {

// Throws what BspTree::build throws.
std::shared_ptr<const bsp::Tree> build_bsp_tree(const Scene& scene, const BspBuildOptions& options,
                                                const Progress& progress, MemoryLedger& ledger);

}  // namespace sightline::engine
