// World -> view -> clip -> screen for one Camera, in double precision.
//
// The view basis is glm::lookAt's (forward f = normalize(target - eye), right s = normalize(f x up),
// true up u = s x f); the projection is OpenGL's right-handed perspective with an off-centre
// window (glFrustum's, for a calibrated K's principal point), except that clip-space z is not used: Sightline clips and interpolates on w (= linear view depth) directly, which keeps
// full precision at every depth (see raster/render_zbuffer.hpp).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>

#include <sightline/camera.hpp>

namespace sightline {

struct LensPoints;  // core/pixel_ray_table.hpp

// Homogeneous clip-space point without z: x_c = x_v * scale_x + shift_x * w,
// y_c = y_v * scale_y + shift_y * w, w = -z_v. The image is -w <= x_c, y_c <= w. For an
// orthographic view x_c = x_v * scale_x, y_c = y_v * scale_y and w = 1; `depth` is the linear view
// depth -z_v either way (w itself for a pinhole).
struct ClipPoint {
  double x = 0.0, y = 0.0, w = 0.0;
  double depth = 0.0;
};

struct ViewTransform {
  glm::dvec3 eye{0.0};
  glm::dvec3 right{1.0, 0.0, 0.0};   // view +X in world space
  glm::dvec3 up{0.0, 1.0, 0.0};      // view +Y in world space
  glm::dvec3 forward{0.0, 0.0, -1.0};  // view -Z in world space
  double scale_x = 1.0;              // 1 / (tan(fov_y / 2) * aspect), or 2 fx / width
  double scale_y = 1.0;              // 1 / tan(fov_y / 2), or 2 fy / height
  // The principal point's offset from the image centre in NDC (0 for a look-at camera): with cx
  // and cy in the Half convention, 2 cx / width - 1 and 1 - 2 cy / height.
  double shift_x = 0.0, shift_y = 0.0;
  double near = 0.01, far = 100.0;
  int width = 1, height = 1;
  // A distorted camera's lens: pixel_ray_direction undistorts each pixel's centre. Every other
  // projection here is the pinhole's, which only the ray caster's callers may rely on with it.
  std::optional<Distortion> distortion;
  // A distorted view's undistorted points, when attached (with_lens in core/pixel_ray_table.hpp):
  // undistorted_point reads them, the same values, instead of solving for each call.
  std::shared_ptr<const LensPoints> lens;
  // An orthographic camera: rays parallel to `forward`, from pixel_ray_origin. scale_x and scale_y
  // are then 2 / (width pixel_size) and 2 / (height pixel_size), the shifts 0; to_clip gives w = 1,
  // and ndc_ray_direction and the clip axes (a pinhole's) are not to be used.
  bool orthographic = false;

  ClipPoint to_clip(const glm::dvec3& world) const {
    const glm::dvec3 d = world - eye;
    const double w = glm::dot(d, forward);
    if (orthographic) return {glm::dot(d, right) * scale_x, glm::dot(d, up) * scale_y, 1.0, w};
    return {glm::dot(d, right) * scale_x + shift_x * w, glm::dot(d, up) * scale_y + shift_y * w, w, w};
  }
  // The world-space direction of the view ray through NDC position (ndc_x, ndc_y) (x right, y up,
  // the image is [-1, 1]^2), scaled so its forward component is 1.
  glm::dvec3 ndc_ray_direction(double ndc_x, double ndc_y) const {
    return forward + right * ((ndc_x - shift_x) / scale_x) + up * ((ndc_y - shift_y) / scale_y);
  }
  // Where the ray through NDC position (ndc_x, ndc_y) starts: the eye, or for an orthographic view
  // that position on the plane through the eye perpendicular to `forward`.
  glm::dvec3 ndc_ray_origin(double ndc_x, double ndc_y) const {
    return orthographic ? eye + right * (ndc_x / scale_x) + up * (ndc_y / scale_y) : eye;
  }
  // The world vectors a, b with x_c = dot(a, p - eye) and y_c = dot(b, p - eye): the frustum's side
  // planes are dot(forward +- a, p - eye) >= 0 and dot(forward +- b, p - eye) >= 0.
  glm::dvec3 clip_x_axis() const { return right * scale_x + forward * shift_x; }
  glm::dvec3 clip_y_axis() const { return up * scale_y + forward * shift_y; }
  // Linear view depth of a world point.
  double depth_of(const glm::dvec3& world) const { return glm::dot(world - eye, forward); }
  // World-space direction through the centre of pixel (x, y), scaled so its forward component is
  // 1: a ray eye + t * dir reaches linear depth t. For a distorted camera, the undistorted ray of
  // the centre (the forward direction where the inverse fails, which validate_camera excludes).
  glm::dvec3 pixel_ray_direction(int x, int y) const;
  // A distorted camera's undistorted (X / Z, Y / Z) of the centre of pixel (x, y), OpenCV's axes
  // (y down): pixel_ray_direction is forward + right p.x - up p.y. Precondition: distortion set.
  glm::dvec2 undistorted_point(int x, int y) const;
  // Where the pixel-centre ray of (x, y) meets the pinhole image plane, in the screen pixels of
  // to_clip's projection (x right, y down, the centre of pixel (i, j) at (i + 0.5, j + 0.5)): the
  // centre itself, or for a distorted view its undistorted point there.
  glm::dvec2 pixel_sample(int x, int y) const;
  // Where that ray starts: the eye, or for an orthographic camera the centre of pixel (x, y) on
  // the plane through the eye perpendicular to `forward`.
  glm::dvec3 pixel_ray_origin(int x, int y) const;
};

// Builds the transform. Precondition: validate_camera(camera) passed.
ViewTransform make_view_transform(const Camera& camera);

// The equivalent 4x4 matrices (glm::lookAt and glm::perspective), for tests and documentation.
glm::dmat4 view_matrix(const Camera& camera);
glm::dmat4 projection_matrix(const Camera& camera);

}  // namespace sightline
