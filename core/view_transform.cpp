#include "core/view_transform.hpp"
#include "core/lens_distortion.hpp"
#include "core/pixel_ray_table.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

namespace sightline {

ViewTransform make_view_transform(const Camera& camera) {
  ViewTransform t;
  t.eye = camera.eye;
  t.forward = glm::normalize(camera.target - camera.eye);
  t.right = glm::normalize(glm::cross(t.forward, camera.up));
  t.up = glm::cross(t.right, t.forward);
  const double width = camera.width, height = camera.height;
  if (camera.orthographic) {
    t.orthographic = true;
    t.scale_x = 2.0 / (width * camera.orthographic->pixel_size);
    t.scale_y = 2.0 / (height * camera.orthographic->pixel_size);
  } else if (camera.pinhole) {
    const Pinhole k = pinhole_of(camera, PixelCenters::Half);
    t.scale_x = 2.0 * k.fx / width;
    t.scale_y = 2.0 * k.fy / height;
    t.shift_x = 2.0 * k.cx / width - 1.0;
    t.shift_y = 1.0 - 2.0 * k.cy / height;
  } else {
    const double tan_half_fov = std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180.0);
    t.scale_y = 1.0 / tan_half_fov;
    t.scale_x = 1.0 / (tan_half_fov * (width / height));
  }
  t.distortion = camera.distortion;
  t.near = camera.near;
  t.far = camera.far;
  t.width = camera.width;
  t.height = camera.height;
  return t;
}

glm::dvec3 ViewTransform::pixel_ray_direction(int x, int y) const {
  // Inverse of the screen mapping in raster/fixed_point.hpp: pixel centre -> NDC -> view.
  const double ndc_x = (2.0 * (x + 0.5)) / width - 1.0;
  const double ndc_y = 1.0 - (2.0 * (y + 0.5)) / height;
  if (orthographic) return forward;
  if (distortion) {
    const glm::dvec2 p = undistorted_point(x, y);
    return forward + right * p.x - up * p.y;
  }
  return ndc_ray_direction(ndc_x, ndc_y);
}

glm::dvec2 ViewTransform::undistorted_point(int x, int y) const {
  if (lens) return lens->points[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
  const double ndc_x = (2.0 * (x + 0.5)) / width - 1.0;
  const double ndc_y = 1.0 - (2.0 * (y + 0.5)) / height;
  // (ndc - shift) / scale is (X / Z, -Y / Z) of the distorted image point: OpenCV's y is down.
  const glm::dvec2 distorted((ndc_x - shift_x) / scale_x, -(ndc_y - shift_y) / scale_y);
  return undistort_normalized(*distortion, distorted).value_or(glm::dvec2(0.0));
}

glm::dvec2 ViewTransform::pixel_sample(int x, int y) const {
  if (!distortion) return {x + 0.5, y + 0.5};
  // to_clip's screen mapping of the direction forward + right p.x - up p.y.
  const glm::dvec2 p = undistorted_point(x, y);
  return {(p.x * scale_x + shift_x + 1.0) * 0.5 * width, (1.0 + p.y * scale_y - shift_y) * 0.5 * height};
}

glm::dvec3 ViewTransform::pixel_ray_origin(int x, int y) const {
  if (!orthographic) return eye;
  return ndc_ray_origin((2.0 * (x + 0.5)) / width - 1.0, 1.0 - (2.0 * (y + 0.5)) / height);
}

glm::dmat4 view_matrix(const Camera& camera) { return glm::lookAt(camera.eye, camera.target, camera.up); }

glm::dmat4 projection_matrix(const Camera& camera) {
  // glm::perspective's, with the principal point's shift in the third column (glFrustum's).
  const ViewTransform t = make_view_transform(camera);
  glm::dmat4 m = glm::perspective(2.0 * std::atan(1.0 / t.scale_y), t.scale_y / t.scale_x, camera.near, camera.far);
  m[0][0] = t.scale_x;
  m[1][1] = t.scale_y;
  m[2][0] = -t.shift_x;
  m[2][1] = -t.shift_y;
  return m;
}

}  // namespace sightline
