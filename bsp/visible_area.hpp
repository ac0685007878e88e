// The exact visible area of every triangle in one view: object-precision face visibility, sub-pixel
// triangles and slivers between pixel centres included.
//
// The sweep is exact coverage's (bsp/exact_coverage.hpp): the BSP fragments front to back, each
// clipped in homogeneous space to near <= w <= far and projected, every pixel keeping its
// uncovered region as convex pieces; each visible part's area is added to its SOURCE triangle
// instead of to a colour. The same culling (CullMode, raster/backface.hpp), the same pinhole
// projection (a camera's distortion is ignored, as exact coverage ignores it) and the same bands
// merged in order, so the result does not depend on the thread count. Coplanar fragments of one
// node come front to back in increasing primitive id (bsp/traversal.hpp), so an overlap of
// coplanar triangles goes to the smaller id, as in the z-buffer.
//
// Error bound (pixels^2, image plane). For every triangle t, with A_t its true visible area inside
// the image and Â_t the computed one:
//
//   |Â_t - A_t| <= B + 2 u Â_t,   B = sum_f (d_f L_f + pi d_f^2 n_f) + 4.2e-14 E,
//
//   d_f = sqrt(3) r_f g_f + 32 u (M_f + W + H),
//
// summed over the projected fragments f (flat ones and ones just outside the image included), with
// u = 2^-53 and W x H the image:
// - r_f: f's largest corner radius (max norm, world units: how far a rounded BSP corner may lie
//   from the exact one; 0 for input vertices) plus 2 u X_f, X_f the largest absolute coordinate
//   of f's corners and of the eye (the rounding of corner - eye);
// - g_f = (W/2 (|a_x| + max |x_ndc|) + H/2 (|a_y| + max |y_ndc|)) max (1 / w) over f's clipped
//   corners (a_x, a_y the clip axes): pixels per world unit of the projection, at most;
// - M_f: f's largest absolute pixel coordinate. So d_f bounds how far f's projected edges lie
//   from the exact ones: the corner rounding, then a first-order count (with margin) of the
//   double clipping, division and pixel-local translation, relative to the view transform as
//   computed;
// - L_f = 2 (width + height) of f's bounding box (grown by d_f) clipped to the image: at least the
//   length of f's edges there; n_f its corner count. The visible region of t is bounded by
//   fragment edges and the image border (exact), so moving every edge by at most d_f changes its
//   area by at most the sum;
// - E: the sum, over the clips of a pixel piece by an m-edged fragment, of m. Each clip drops at
//   most m + 1 parts of kMinArea = 1e-15 px^2 or less and merges at most 4 m vertices closer than
//   1e-14 px (a merge inside a unit pixel changes at most 1e-14 px^2):
//   (m + 1) 1e-15 + 4 m 1e-14 <= 4.2e-14 m;
// - 2 u Â_t: the compensated summation of the parts.
// B is a bound for the whole view, returned as error_bound_px2. Consequences: every triangle with
// A_t > B is listed (the threshold is 0: every computed area > 0 is reported); a listed triangle
// with Â_t > B (1 + 4u) is truly visible; ones listed with Â_t <= B may be rounding ghosts.
// B sums the edges of the whole view, so it is loose for any one triangle (whose error comes from
// its own visible boundary only, about d_f times its length: ~1e-11 px^2), but it holds for every
// triangle, listed or not. Measured B: 2e-10 .. 9e-10 px^2 on 40 x 30 views of small soups, 1e-6
// with the near plane at 0.05 inside one, 4.4e-6 px^2 on a 100k-triangle scan at 640 x 480 (the
// 32 u (M_f + W + H) term dominates; tests/bsp/visible_area_test.cpp, bench/visible_area_bench.cpp).
//
// Solid angle: each part's exact solid angle as seen from the eye (the Van Oosterom-Strackee
// formula on the fan of the part's vertices mapped onto the view plane at depth 1), summed
// like the areas. Its error is at most B / (f_x f_y) steradians (f the focal lengths in pixels,
// the largest steradians per pixel^2, at the principal point) plus the same relative 2 u.
#pragma once

#include <cstdint>
#include <vector>

#include "bsp/bsp_tree.hpp"
#include "raster/backface.hpp"
#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>

namespace sightline::bsp {

struct VisibleAreaOptions {
  CullMode cull = CullMode::Auto;
  bool solid_angle = true;  // also integrate each part's solid angle (about 2 atan2 per part)
};

struct VisibleTriangle {
  std::uint32_t triangle = 0;  // primitive id
  double area_px2 = 0.0;       // visible area on the image plane, pixels^2
  double solid_angle_sr = 0.0; // the same region's solid angle from the eye (0 when not asked for)
};

struct VisibleAreas {
  std::vector<VisibleTriangle> triangles;  // every triangle with computed area > 0, by increasing id
  double error_bound_px2 = 0.0;  // B of the header comment, for this view
  double covered_px2 = 0.0;      // sum of the areas (the image area any triangle covers)
};

// The visible area of every triangle of the scene seen by `camera`. Counters (fragments, culled,
// clipped, pixel visits, visible parts, traversal, time) go to `stats` when given.
// Preconditions: validate_camera(camera) passed; the tree was built from this scene and
// attach_scene_planes was called (as for render_exact_coverage).
VisibleAreas compute_visible_areas(const Scene& scene, const Tree& tree, const Camera& camera,
                                   const VisibleAreaOptions& options = {}, ExactCoverageStats* stats = nullptr);

}  // namespace sightline::bsp
