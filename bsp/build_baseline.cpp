// The plain-double benchmark baseline: TreeBuilder with the double kernel.
#include "bsp/build_baseline.hpp"

#include "bsp/tree_builder_p.hpp"

namespace sightline::bsp {

Tree build_tree_plain_double(const Scene& scene, const BuildOptions& options, std::uint64_t* lost_fragments) {
  detail::TreeBuilder<detail::DoubleKernel> builder(scene, options);
  Tree tree = builder.build();
  if (lost_fragments) *lost_fragments = builder.lost_fragments();
  return tree;
}

}  // namespace sightline::bsp
