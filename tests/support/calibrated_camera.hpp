// A calibrated camera close to a look-at one: fx != fy, the principal point off the image centre,
// stated in either pixel-centre convention. The tests render these wherever they render look-at
// cameras, so that nothing in the engine may rely on square pixels or a centred principal point.
#pragma once

#include <sightline/camera.hpp>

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

}  // namespace sightline::testing
