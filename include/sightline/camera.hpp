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

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>

#include <sightline/export.hpp>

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

// Throws Error(InvalidArgument, subject, ...) when the camera cannot produce an image: non-finite values,
// eye == target, up parallel to the view direction, fov outside (0, 180), near <= 0,
// far <= near, or a width/height outside [1, kMaxImageSide].
SL_API void validate_camera(const Camera& camera, const std::string& subject);

// Pinhole intrinsics and extrinsics in the OpenCV / Open3D convention:
// - K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] in pixels, where (u, v) = (0, 0) is the centre of the
//   top-left pixel (Sightline's pixel (x, y) is centred at u = x, v = y);
// - world_to_camera = [R | t; 0 0 0 1] maps world points to camera coordinates with +X right,
//   +Y down and +Z forward (the camera looks down +Z).
// glm matrices are column-major: K[2][0] is cx, world_to_camera[3] is (t, 1).
struct CameraIntrinsics {
  glm::dmat3 k{1.0};
  glm::dmat4 world_to_camera{1.0};
};

// The camera of `intrinsics` with an image of width x height and clip planes near, far. Against
// Camera's contract: eye = -R^T t, view direction R^T (0, 0, 1), up = -R^T (0, 1, 0) and
// fov_y_deg = 2 atan(height / (2 fy)). Sightline's pinhole has square pixels and its principal
// point at the image centre, so K must have fx = fy (to a relative 1e-9) and
// (cx, cy) = ((width - 1) / 2, (height - 1) / 2) (to 1e-6 pixels), and R must be a rotation
// (orthonormal to 1e-6, determinant +1). Throws Error(InvalidArgument, "intrinsics", ...) naming what differs, and
// what validate_camera throws.
SL_API Camera camera_from_intrinsics(const CameraIntrinsics& intrinsics, int width, int height, double near, double far);

// The intrinsics and extrinsics of a camera (the inverse of camera_from_intrinsics).
// Precondition: validate_camera(camera) passed.
SL_API CameraIntrinsics intrinsics_of(const Camera& camera);

}  // namespace sightline
