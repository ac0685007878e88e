// The one camera every renderer takes.
//
// Conventions (stated once, used everywhere):
// - Right-handed world. The camera looks from `eye` towards `target`; view space is glm::lookAt's:
//   the camera looks down -Z, +X is right, +Y is up.
// - Projection is a right-handed OpenGL-style perspective with vertical field of view `fov_y_deg`
//   and aspect width/height. Clip w equals the linear view depth (distance along the forward axis).
// - Pixel (x, y): x to the right, y down, row 0 is the top row. A pixel's sample is its centre
//   (x + 0.5, y + 0.5). Depth in a Frame is linear view depth in scene units.
#pragma once

#include <glm/vec3.hpp>
#include <string>

namespace sightline {

struct Camera {
  glm::dvec3 eye{0.0, 0.0, 1.0};
  glm::dvec3 target{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y_deg = 45.0;
  int width = 1024;
  int height = 768;
  double near = 0.01;
  double far = 100.0;
};

// A camera as written in a JSON file: eye and target always; `up` defaults to +Y and fov to 45.
// Image size and clip planes may be left out, to be completed from the scene (resolve_camera).
struct CameraSpec {
  Camera camera;
  bool has_size = false;  // width and height were given
  bool has_clip = false;  // near and far were given
};

// Largest accepted image side, in pixels.
inline constexpr int kMaxImageSide = 16384;

// Throws Error(subject, ...) when the camera cannot produce an image: non-finite values,
// eye == target, up parallel to the view direction, fov outside (0, 180), near <= 0,
// far <= near, or a width/height outside [1, kMaxImageSide].
void validate_camera(const Camera& camera, const std::string& subject);

}  // namespace sightline
