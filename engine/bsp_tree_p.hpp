// The engine's own way to build a BspTree: counted in the ledger of the call that needs the tree
// (a render that builds it on first use), not in one of its own.
#pragma once

#include <sightline/bsp.hpp>

#include "core/memory_budget.hpp"

namespace sightline {

struct BspTreeAccess {
  static BspTree build(const Scene& scene, const BspBuildOptions& options, const Progress& progress, MemoryLedger& ledger);
};

}  // namespace sightline
