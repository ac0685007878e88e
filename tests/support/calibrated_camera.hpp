// A calibrated camera close to a look-at one: fx != fy, the principal point off the image centre,
// stated in either pixel-centre convention. The tests render these wherever they render look-at
// cameras, so that nothing in the engine may rely on square pixels or a centred principal point.
// Lens variants and orthographic variants of those views, likewise, so that nothing relies on a single eye point.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include <sightline/camera.hpp>

#include "core/view_transform.hpp"

namespace sightline::testing {

// `variant` picks one of four: the convention alternates, and the principal point moves to
// another quadrant; fx is 9% longer than the look-at camera's focal length, fy 5% shorter.
inline Camera calibrated_variant(const Camera& look_at, int variant) {
  const PixelCenters centers = variant % 2 ? PixelCenters::Half : PixelCenters::Integer;
  CameraIntrinsics in = intrinsics_of(look_at, centers);
  const double sx = (variant / 2) % 2 ? -1.0 : 1.0, sy = variant % 3 ? 1.0 : -1.0;
  in.k[0][0] *= 1.09;
  in.k[1][1] *= 0.95;
  in.k[2][0] += sx * 0.07 * look_at.width;
  in.k[2][1] += sy * 0.05 * look_at.height;
  return camera_from_intrinsics(in, look_at.width, look_at.height, look_at.near, look_at.far);
}

// calibrated_variant(look_at, variant) through one of three lenses (variant % 3): OpenCV's barrel
// with tangential terms, OpenCV's pincushion with a rational term, or a fisheye; moderate enough
// for the look-at camera's fields of view up to about 70 degrees.
inline Camera lens_variant(const Camera& look_at, int variant) {
  Camera c = calibrated_variant(look_at, variant);
  switch (variant % 3) {
    case 0: c.distortion = Distortion{.k1 = -0.25, .k2 = 0.08, .p1 = 0.002, .p2 = -0.001}; break;
    case 1: c.distortion = Distortion{.k1 = 0.15, .k2 = 0.03, .k4 = 0.02}; break;
    default: {
      c.distortion = Distortion{.model = Distortion::Model::Fisheye, .k1 = 0.05, .k2 = -0.01, .k3 = 0.002};
      // A fisheye's distorted radius is an angle: a longer focal length keeps the corners within
      // 1.2 radians (about 70 degrees) of the axis.
      Pinhole& k = *c.pinhole;
      double corner = 0.0;
      for (const double u : {0.0, double(c.width)})
        for (const double v : {0.0, double(c.height)}) corner = std::max(corner, std::hypot((u - k.cx) / k.fx, (v - k.cy) / k.fy));
      if (corner > 1.2) k.fx *= corner / 1.2, k.fy *= corner / 1.2;
      break;
    }
  }
  return c;
}

// The orthographic camera with `look_at`'s pose, image size and clip planes whose image spans
// what the look-at camera sees at the depth of its target (so both show about the same scene).
inline Camera orthographic_variant(const Camera& look_at) {
  const ViewTransform view = make_view_transform(look_at);
  const double target_depth = glm::dot(look_at.target - look_at.eye, view.forward);
  Camera c = look_at;
  c.pinhole.reset();
  c.distortion.reset();
  c.orthographic = Orthographic{2.0 * target_depth / (view.scale_y * look_at.height)};
  return c;
}

}  // namespace sightline::testing
