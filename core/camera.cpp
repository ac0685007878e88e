#include <sightline/camera.hpp>

#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <sightline/error.hpp>

#include "core/lens_distortion.hpp"

namespace sightline {
namespace {

bool is_finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

const char* pixel_centers_name(PixelCenters centers) { return centers == PixelCenters::Half ? "half" : "integer"; }

std::optional<PixelCenters> pixel_centers_from_name(const std::string& name) {
  if (name == "integer") return PixelCenters::Integer;
  if (name == "half") return PixelCenters::Half;
  return std::nullopt;
}

void validate_camera(const Camera& camera, const std::string& subject) {
  // Check every value once here, so renderers can trust the camera.
  if (!is_finite(camera.eye) || !is_finite(camera.target) || !is_finite(camera.up))
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("camera eye ({}, {}, {}), target ({}, {}, {}) and up ({}, {}, {}) must be finite numbers "
                            "(a pose's translation past the range of doubles gives such)",
                            camera.eye.x, camera.eye.y, camera.eye.z, camera.target.x, camera.target.y, camera.target.z,
                            camera.up.x, camera.up.y, camera.up.z));
  const glm::dvec3 view = camera.target - camera.eye;
  const double view_length = glm::length(view);
  // Relative to how far the eye is from the origin (no absolute floor, so a scene 1e-20 across
  // can be looked at), and above where squaring its components would underflow.
  if (!(view_length > 0.0) || view_length <= std::max(1e-12 * glm::length(camera.eye), 1e-100))
    throw Error(ErrorKind::InvalidArgument, subject, "camera eye equals target: there is no view direction");
  const double up_length = glm::length(camera.up);
  if (!(up_length > 0.0)) throw Error(ErrorKind::InvalidArgument, subject, "camera up vector is zero");
  const double sin_angle = glm::length(glm::cross(view / view_length, camera.up / up_length));
  if (sin_angle < 1e-9)
    throw Error(ErrorKind::InvalidArgument, subject, "camera up vector is parallel to the view direction");
  // The size first: the checks of K and of an orthographic extent are relative to it.
  if (camera.width < 1 || camera.width > kMaxImageSide || camera.height < 1 || camera.height > kMaxImageSide)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("image size {}x{} is outside 1..{} per side", camera.width, camera.height, kMaxImageSide));
  if (camera.orthographic) {
    if (camera.pinhole || camera.distortion)
      throw Error(ErrorKind::InvalidArgument, subject,
                  "an orthographic camera takes no calibrated K or lens distortion (both are a pinhole's)");
    const double size = camera.orthographic->pixel_size;
    // The rays start across the image's extent: past 1e30 scene units their origins leave what
    // float32 ray casting (and any scene) holds, below 1e-290 the pixel offsets underflow.
    const double smallest = size * std::min(camera.width, camera.height), largest = size * std::max(camera.width, camera.height);
    if (!std::isfinite(size) || !(size > 0.0) || !(smallest >= 1e-290) || !(largest <= 1e30))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("orthographic pixel_size must be a positive finite number, with the image's extent "
                              "(pixel_size x side) within 1e-290..1e30 scene units; got {} for {}x{}",
                              size, camera.width, camera.height));
  } else if (camera.pinhole) {
    const Pinhole& k = *camera.pinhole;
    if (!std::isfinite(k.fx) || !std::isfinite(k.fy) || !std::isfinite(k.cx) || !std::isfinite(k.cy))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("K has a non-finite entry (fx {}, fy {}, cx {}, cy {})", k.fx, k.fy, k.cx, k.cy));
    // Below 1e-6 of the image side the field of view exceeds 179.9999 degrees and the pixel rays'
    // sideways components (side / f) stop being numbers a renderer can use.
    // Above 1e12 times the side a pixel spans under 1e-12 radians: its ray differs from its
    // neighbour's in the last few digits of a double, and no renderer can tell them apart.
    if (!(k.fx > 1e-6 * camera.width) || !(k.fy > 1e-6 * camera.height) || !(k.fx <= 1e12 * camera.width) ||
        !(k.fy <= 1e12 * camera.height))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("fx and fy must be within 1e-6..1e12 times the image's width and height, got {} and {} "
                              "for {}x{}",
                              k.fx, k.fy, camera.width, camera.height));
  } else if (camera.distortion) {
    throw Error(ErrorKind::InvalidArgument, subject, "a lens distortion needs a calibrated K (fx, fy, cx, cy)");
  } else if (!std::isfinite(camera.fov_y_deg) || camera.fov_y_deg < 1e-10 || camera.fov_y_deg >= 180.0) {
    // The same bound as fx's above 1e12 times the side, in degrees.
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("fov_y_deg must be in [1e-10, 180), got {}", camera.fov_y_deg));
  }
  if (!std::isfinite(camera.near) || camera.near <= 0.0)
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("near must be > 0, got {}", camera.near));
  if (!std::isfinite(camera.far) || camera.far <= camera.near)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("far must be > near ({}), got {}", camera.near, camera.far));
  if (camera.distortion) validate_distortion(camera, subject);
}

Camera orthographic_camera(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, double pixel_size,
                           int width, int height, double near, double far) {
  const Camera c{.eye = eye, .target = target, .up = up, .width = width, .height = height, .near = near, .far = far,
                 .orthographic = Orthographic{pixel_size}};
  validate_camera(c, "camera");
  return c;
}

}  // namespace sightline
