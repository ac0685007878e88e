// A calibrated camera close to a look-at one: fx != fy, the principal point off the image centre,
// stated in either pixel-centre convention. The tests render these wherever they render look-at
// cameras, so that nothing in the engine may rely on square pixels or a centred principal point.
// Orthographic variants of those views, likewise, so that nothing relies on a single eye point.
#pragma once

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
