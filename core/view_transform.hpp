// World -> view -> clip -> screen for one Camera, in double precision.
//
// The view basis is glm::lookAt's (forward f = normalize(target - eye), right s = normalize(f x up),
// true up u = s x f); the projection is OpenGL's right-handed perspective, except that clip-space z
// is not used: Sightline clips and interpolates on w (= linear view depth) directly, which keeps
// full precision at every depth (see raster/render_zbuffer.hpp).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <sightline/camera.hpp>

namespace sightline {

// Homogeneous clip-space point without z: x_c = x_v * scale_x, y_c = y_v * scale_y, w = -z_v.
struct ClipPoint {
  double x = 0.0, y = 0.0, w = 0.0;
};

struct ViewTransform {
  glm::dvec3 eye{0.0};
  glm::dvec3 right{1.0, 0.0, 0.0};   // view +X in world space
  glm::dvec3 up{0.0, 1.0, 0.0};      // view +Y in world space
  glm::dvec3 forward{0.0, 0.0, -1.0};  // view -Z in world space
  double scale_x = 1.0;              // 1 / (tan(fov_y / 2) * aspect)
  double scale_y = 1.0;              // 1 / tan(fov_y / 2)
  double near = 0.01, far = 100.0;
  int width = 1, height = 1;

  ClipPoint to_clip(const glm::dvec3& world) const {
    const glm::dvec3 d = world - eye;
    return {glm::dot(d, right) * scale_x, glm::dot(d, up) * scale_y, glm::dot(d, forward)};
  }
  // Linear view depth of a world point.
  double depth_of(const glm::dvec3& world) const { return glm::dot(world - eye, forward); }
  // World-space direction through the centre of pixel (x, y), scaled so its forward component is
  // 1: a ray eye + t * dir reaches linear depth t.
  glm::dvec3 pixel_ray_direction(int x, int y) const;
};

// Builds the transform. Precondition: validate_camera(camera) passed.
ViewTransform make_view_transform(const Camera& camera);

// The equivalent 4x4 matrices (glm::lookAt and glm::perspective), for tests and documentation.
glm::dmat4 view_matrix(const Camera& camera);
glm::dmat4 projection_matrix(const Camera& camera);

}  // namespace sightline
