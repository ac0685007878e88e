// The exact build: TreeBuilder with the exact kernel, and the per-triangle preparation both
// builds share.
#include "bsp/build_tree.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "bsp/tree_builder_p.hpp"

namespace sightline::bsp {
namespace detail {

void prepare_triangles(const Scene& scene, BuildGeometry& geometry, std::vector<std::uint8_t>& degenerate) {
  const std::size_t n = scene.triangles.size();
  geometry.apex.assign(n, glm::dvec3(0.0));
  degenerate.assign(n, 0);
  // Independent per triangle, so the result does not depend on the split into ranges.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      const Triangle& tri = scene.triangles[t];
      const glm::dvec3 &a = scene.vertices[tri[0]], &b = scene.vertices[tri[1]], &c = scene.vertices[tri[2]];
      if (collinear(a, b, c)) {
        degenerate[t] = 1;
        continue;
      }
      geometry.apex[t] = apex_point(a, b, c);
    }
  });
}

}  // namespace detail

Tree build_tree(const Scene& scene, const BuildOptions& options) {
  detail::TreeBuilder<detail::ExactKernel> builder(scene, options);
  return builder.build();
}

}  // namespace sightline::bsp
