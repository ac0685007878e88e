#include <sightline/camera.hpp>

#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <sightline/error.hpp>

namespace sightline {
namespace {

bool is_finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

void validate_camera(const Camera& camera, const std::string& subject) {
  // Check every value once here, so renderers can trust the camera.
  if (!is_finite(camera.eye) || !is_finite(camera.target) || !is_finite(camera.up))
    throw Error(ErrorKind::InvalidArgument, subject, "camera eye, target and up must be finite numbers");
  const glm::dvec3 view = camera.target - camera.eye;
  const double view_length = glm::length(view);
  if (!(view_length > 0.0) || view_length <= 1e-12 * std::max(glm::length(camera.eye), 1.0))
    throw Error(ErrorKind::InvalidArgument, subject, "camera eye equals target: there is no view direction");
  const double up_length = glm::length(camera.up);
  if (!(up_length > 0.0)) throw Error(ErrorKind::InvalidArgument, subject, "camera up vector is zero");
  const double sin_angle = glm::length(glm::cross(view / view_length, camera.up / up_length));
  if (sin_angle < 1e-9)
    throw Error(ErrorKind::InvalidArgument, subject, "camera up vector is parallel to the view direction");
  if (!std::isfinite(camera.fov_y_deg) || camera.fov_y_deg <= 0.0 || camera.fov_y_deg >= 180.0)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("fov_y_deg must be in (0, 180), got {}", camera.fov_y_deg));
  if (!std::isfinite(camera.near) || camera.near <= 0.0)
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("near must be > 0, got {}", camera.near));
  if (!std::isfinite(camera.far) || camera.far <= camera.near)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("far must be > near ({}), got {}", camera.near, camera.far));
  if (camera.width < 1 || camera.width > kMaxImageSide || camera.height < 1 || camera.height > kMaxImageSide)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("image size {}x{} is outside 1..{} per side", camera.width, camera.height, kMaxImageSide));
}

}  // namespace sightline
