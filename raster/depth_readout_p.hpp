// How the z-buffer's stored depth becomes a Frame's linear depth (fixed_point.hpp linear_depth).
// Plain data only: the per-instruction-set tile kernels include it (binned_triangle_p.hpp).
#pragma once

namespace sightline::raster {

// 1 / q for a pinhole; for an orthographic view far - (q - 1) range, in float32.
struct DepthReadout {
  bool orthographic = false;
  float far = 0.0f, range = 0.0f;  // far and far - near, rounded to float
};

}  // namespace sightline::raster
