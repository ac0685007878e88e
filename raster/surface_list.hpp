// The set-up triangles of a view in primitive-id order: the input of the image-space
// visible-surface methods (scanline, Warnock), snapped exactly as the z-buffer snaps them.
#pragma once

#include <cstdint>
#include <vector>

#include <sightline/scene.hpp>
#include "raster/primitive_setup.hpp"

namespace sightline::raster {

struct Surface {
  TriangleSetup setup;
  std::uint32_t id = kNoHit;
};

std::vector<Surface> make_surface_list(const Scene& scene, const PreparedView& prepared, PrimitiveStats& stats);

// The plane of a surface's 1/w at a sample, in double: sum of depth_weight_i * E_i. The float
// expression TriangleSetup::inv_w_at is this sum rounded (a few ulps), so a lead of more than
// kDepthOrderMargin (relative) in this sum fixes the order of the float values too.
inline double plane_inv_w(const TriangleSetup& t, std::int64_t px, std::int64_t py) {
  return double(t.depth_weight[0]) * double(t.edge(0, px, py)) + double(t.depth_weight[1]) * double(t.edge(1, px, py)) +
         double(t.depth_weight[2]) * double(t.edge(2, px, py));
}
inline constexpr double kDepthOrderMargin = 0x1p-20;

}  // namespace sightline::raster
