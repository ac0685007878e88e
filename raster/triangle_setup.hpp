// Triangle setup for the fixed-point rasterizer: snapped vertices, integer edge functions with
// the top-left fill rule, pixel bounds, and the weights of perspective-correct depth.
//
// Edge function E_i (opposite vertex i, edge v_{i+1} -> v_{i+2}) at a sample P:
//   E_i(P) = a_i * P.x + b_i * P.y + c_i, exact in int64.
// Vertices are ordered so the doubled signed area is positive; then the sample is inside when
// every E_i >= bias_i, where bias_i is 0 on top and left edges and 1 on the others (D3D/GL
// top-left rule in y-down screen space: a top edge is horizontal with the triangle below it, a
// left edge goes up along the triangle's left side). Two triangles sharing an edge therefore
// never both cover a sample on it, and never both miss it.
//
// Depth is 1/w (reversed: larger is nearer), interpolated perspective-correctly as
//   inv_w(P) = (depth_weight[0] * float(E_0) + depth_weight[1] * float(E_1)) + depth_weight[2] * float(E_2),
// with depth_weight[i] = float(q_i / area2), where q_i is the 1/w of the *unsnapped* triangle's
// screen-space plane at snapped vertex i. Snapping thus decides coverage only: the depth at a
// sample is the true depth there, not that of a plane tilted by moving the vertices. Every term
// is >= 0 inside the triangle, so there is no cancellation: the result is within a few float32
// ulps (~2e-7 relative) of the exact value at every depth. The fast rasterizer must evaluate
// exactly this expression.
#pragma once

#include <array>
#include <cstdint>

#include "raster/fixed_point.hpp"
#include "core/view_transform.hpp"

namespace sightline::raster {

struct TriangleSetup {
  std::array<FixedPoint, 3> vertex;  // reordered so area2 > 0
  std::int64_t area2 = 0;            // twice the signed area, fixed units^2, > 0
  std::array<std::int64_t, 3> a{}, b{}, c{};
  std::array<std::int64_t, 3> bias{};
  std::array<float, 3> depth_weight{};
  std::array<double, 3> inv_w{};      // 1 / w of each (reordered) vertex
  std::array<double, 3> plane_inv_w{};  // 1 / w of the unsnapped plane at each snapped vertex (q_i)
  int min_x = 0, max_x = -1, min_y = 0, max_y = -1;  // inclusive pixel bounds, clamped to the image
  bool mirrored = false;             // vertices 1 and 2 were swapped to make area2 positive

  std::int64_t edge(int i, std::int64_t px, std::int64_t py) const { return a[i] * px + b[i] * py + c[i]; }
  bool covers(std::int64_t e0, std::int64_t e1, std::int64_t e2) const {
    return e0 >= bias[0] && e1 >= bias[1] && e2 >= bias[2];
  }
  float inv_w_at(std::int64_t e0, std::int64_t e1, std::int64_t e2) const {
    return (depth_weight[0] * static_cast<float>(e0) + depth_weight[1] * static_cast<float>(e1)) +
           depth_weight[2] * static_cast<float>(e2);
  }
  // The same depth in double, without the float32 roundings: for the depth-format experiments
  // (raster/depth_format.hpp), which must see what their storage loses, not what float32 1/w does.
  double inv_w_at_exact(std::int64_t e0, std::int64_t e1, std::int64_t e2) const {
    return (static_cast<double>(e0) * plane_inv_w[0] + static_cast<double>(e1) * plane_inv_w[1] +
            static_cast<double>(e2) * plane_inv_w[2]) /
           static_cast<double>(area2);
  }
  // Perspective-correct barycentric weights of the sample, in the caller's original vertex order
  // (undoing the swap made for a positive area): attribute = sum of weight_i * attribute_i.
  std::array<double, 3> perspective_barycentrics(std::int64_t e0, std::int64_t e1, std::int64_t e2) const {
    const double w0 = static_cast<double>(e0) * inv_w[0], w1 = static_cast<double>(e1) * inv_w[1],
                 w2 = static_cast<double>(e2) * inv_w[2];
    const double sum = w0 + w1 + w2;
    return mirrored ? std::array<double, 3>{w0 / sum, w2 / sum, w1 / sum} : std::array<double, 3>{w0 / sum, w1 / sum, w2 / sum};
  }
};

// Snaps a triangle (all w > 0, inside the guard band) and sets it up. Returns false when it
// covers no sample for sure: zero snapped area, or pixel bounds outside the image.
bool setup_triangle(const std::array<ClipPoint, 3>& clip, const ScreenMapping& mapping, TriangleSetup& out);

}  // namespace sightline::raster
