#include "core/view_transform.hpp"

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
  const double tan_half_fov = std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180.0);
  const double aspect = static_cast<double>(camera.width) / static_cast<double>(camera.height);
  t.scale_y = 1.0 / tan_half_fov;
  t.scale_x = 1.0 / (tan_half_fov * aspect);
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
  return forward + right * (ndc_x / scale_x) + up * (ndc_y / scale_y);
}

glm::dmat4 view_matrix(const Camera& camera) { return glm::lookAt(camera.eye, camera.target, camera.up); }

glm::dmat4 projection_matrix(const Camera& camera) {
  const double aspect = static_cast<double>(camera.width) / static_cast<double>(camera.height);
  return glm::perspective(camera.fov_y_deg * std::numbers::pi / 180.0, aspect, camera.near, camera.far);
}

}  // namespace sightline
