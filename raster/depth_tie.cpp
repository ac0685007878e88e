// Exact tie-breaking of the z-buffer depth test (raster/depth_tie.hpp).
#include "raster/depth_tie.hpp"

#include "core/exact_predicates.hpp"

namespace sightline::raster {

bool DepthTieResolver::candidate_wins(std::uint32_t candidate, std::uint32_t stored, int x, int y) const {
  const auto plane = [&](std::uint32_t id) {
    const Triangle& t = scene_->triangles[id];
    return PlanePoints{scene_->vertices[t[0]], scene_->vertices[t[1]], scene_->vertices[t[2]]};
  };
  const int order = nearer_plane_along_pixel_ray(view_, x, y, plane(candidate), plane(stored));
  return order > 0 || (order == 0 && candidate < stored);
}

}  // namespace sightline::raster
