// A plain-double build of the same tree, for benchmarks only (never the product path): the same
// heuristic and the same plane-based fragments, but side tests are the sign of a double
// evaluation and split vertices are solved in double. It measures what exactness costs; its trees
// can be wrong (fragments on the wrong side, lost slivers).
#pragma once

#include <cstdint>

#include "bsp/build_tree.hpp"

namespace sightline::bsp {

// lost_fragments (optional): splits that came out inconsistent, whose fragment was kept unsplit.
Tree build_tree_plain_double(const Scene& scene, const BuildOptions& options, std::uint64_t* lost_fragments = nullptr);

}  // namespace sightline::bsp
