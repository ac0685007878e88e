// Screen-space fixed point for the rasterizer.
//
// A screen position is an int64 in units of 2^-S pixel (S = sub-pixel bits, 1..16, default 8 as in
// GL/D3D), measured from the image centre, x right and y down. Pixel (x, y) samples its centre
// ((2x + 1 - W) * 2^(S-1), (2y + 1 - H) * 2^(S-1)), an exact integer. Coordinates stay within
// +-2^29 units (the guard band is sized for it), so edge functions, products of two coordinate
// differences (<= 2^30 each), fit in int64 with room to spare.
#pragma once

#include <cmath>
#include <cstdint>

#include "raster/clip_homogeneous.hpp"
#include "raster/depth_readout_p.hpp"
#include "core/view_transform.hpp"
#include <sightline/bounds.hpp>
#include <sightline/camera.hpp>
#include <sightline/options.hpp>

namespace sightline::raster {

inline constexpr std::int64_t kMaxFixedCoordinate = std::int64_t{1} << 29;

struct ScreenMapping {
  int width = 1, height = 1;
  int subpixel_bits = kDefaultSubpixelBits;
  double fixed_per_ndc_x = 1.0;  // W * 2^(S-1): NDC x -> fixed units
  double fixed_per_ndc_y = 1.0;  // H * 2^(S-1)
  // An orthographic view stores depth affinely (set_depth_mapping).
  bool orthographic = false;
  double far = 1.0, inverse_depth_range = 1.0;  // 1 / (far - near)
  // The irregular z-buffer's samples lie anywhere on the grid (raster/irregular_zbuffer.hpp): set
  // up triangles whose bounds hold no pixel centre too.
  bool samples_anywhere = false;
};

struct FixedPoint {
  std::int64_t x = 0, y = 0;
};

// Throws Error(InvalidArgument, "RenderOptions::subpixel_bits") unless 1 <= bits <= kMaxSubpixelBits.
void validate_subpixel_bits(int bits);

// Throws Error(InvalidArgument, "RenderOptions::subpixel_bits") when an image side times 2^bits
// leaves the fixed-point range: the guard band would be narrower than the image (at 16 bits, a side
// over 14,336 pixels), and triangles near its border would be clipped away.
void validate_fixed_point_range(int width, int height, int subpixel_bits);

// Throws Error(InvalidArgument, "camera") when an orthographic image is so small against the scene
// that the clipper's doubles cannot place vertices to a pixel: a vertex r from the view's centre
// is r / half-extent in NDC, carrying 2^-53 of that, times half the image's side in pixels; past
// (reach / half-extent) x side = 2^40 that error nears 2^-13 px. (A view 1e-50 units across of a
// triangle 1 unit off drew a quarter of its pixels.)
void validate_orthographic_magnification(const Camera& camera, const Bounds& scene_bounds);

// Precondition: 1 <= subpixel_bits <= kMaxSubpixelBits, image sides <= kMaxImageSide.
ScreenMapping make_screen_mapping(int width, int height, int subpixel_bits);

// The clip volume whose guard band keeps snapped coordinates within kMaxFixedCoordinate (with a
// 1/8 margin for rounding in clipping).
ClipVolume make_clip_volume(const ViewTransform& view, const ScreenMapping& mapping);

// Makes `m` store the depth of `view` (orthographic or not).
inline void set_depth_mapping(const ViewTransform& view, ScreenMapping& m) {
  m.orthographic = view.orthographic;
  m.far = view.far;
  m.inverse_depth_range = 1.0 / (view.far - view.near);
}

// What the depth buffer stores for a clip point, larger = nearer, a function that is affine in
// screen space across a triangle: 1 / w for a pinhole; for an orthographic view (w = 1, view depth
// itself affine) 1 + (far - depth) / (far - near), from 2 at the near plane to 1 at the far plane,
// so that it stays positive (0 is "nothing drawn") with float32's 2^-23 resolution of the clip range.
inline double stored_depth(const ClipPoint& p, const ScreenMapping& m) {
  return m.orthographic ? 1.0 + (m.far - p.depth) * m.inverse_depth_range : 1.0 / p.w;
}

// The linear view depth of a stored value (the inverse of stored_depth).
inline double linear_depth_of_stored(double stored, const ScreenMapping& m) {
  return m.orthographic ? m.far - (stored - 1.0) / m.inverse_depth_range : 1.0 / stored;
}

// How a stored float value q > 0 becomes the Frame's linear depth, the same on every path: 1 / q,
// or for an orthographic view far - (q - 1) (far - near) in float32 (q - 1 is exact near [1, 2]).
inline DepthReadout depth_readout(const ScreenMapping& m) {
  return {m.orthographic, static_cast<float>(m.far), static_cast<float>(1.0 / m.inverse_depth_range)};
}

inline float linear_depth(float stored, const DepthReadout& r) {
  return r.orthographic ? r.far - (stored - 1.0f) * r.range : 1.0f / stored;
}

// Perspective divide and snap to the nearest fixed-point position (ties to even). Precondition: w > 0.
inline FixedPoint snap_to_fixed(const ClipPoint& p, const ScreenMapping& m) {
  return {std::llrint((p.x / p.w) * m.fixed_per_ndc_x), std::llrint(-(p.y / p.w) * m.fixed_per_ndc_y)};
}

// Fixed-point coordinates of pixel centres.
inline std::int64_t sample_x(int x, const ScreenMapping& m) {
  return static_cast<std::int64_t>(2 * x + 1 - m.width) << (m.subpixel_bits - 1);
}
inline std::int64_t sample_y(int y, const ScreenMapping& m) {
  return static_cast<std::int64_t>(2 * y + 1 - m.height) << (m.subpixel_bits - 1);
}

}  // namespace sightline::raster
