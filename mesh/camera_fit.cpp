#include "mesh/camera_fit.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include <fmt/format.h>

#include <sightline/error.hpp>
#include <sightline/scene.hpp>

namespace sightline {

void fit_clip_planes(Camera& camera, const Bounds& bounds) {
  const double diagonal = std::max(bounds.diagonal(), 1e-30);
  const double nearest = bounds.distance_to(camera.eye);
  const double farthest = bounds.farthest_distance(camera.eye);
  // A point at distance d from the eye has view depth <= d, so [near, far] covers the box.
  camera.far = farthest * 1.01 + 1e-6 * diagonal;
  camera.near = std::max(nearest * 0.99, 1e-4 * diagonal);
  if (camera.near >= camera.far) camera.near = camera.far * 1e-4;
}

Camera frame_bounds(const Bounds& bounds, int width, int height, double fov_y_deg) {
  if (bounds.empty()) throw Error(ErrorKind::InvalidArgument, "", "cannot frame an empty scene");
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fov_y_deg = fov_y_deg;
  camera.up = {0.0, 1.0, 0.0};
  camera.target = bounds.center();
  // The bounding sphere, kept above a billionth of its distance from the origin (the eye must be
  // distinguishable from the target in doubles); a scene of one point gets a radius of its own.
  // No absolute floor for a scene of size: a mesh 1e-10 across is framed as one 1 across is.
  const double half_diagonal = 0.5 * bounds.diagonal(), floor = 1e-9 * glm::length(camera.target);
  const double radius = half_diagonal > 0.0 ? std::max(half_diagonal, floor) : std::max(floor, 1e-9);
  // Fit the bounding sphere into the narrower of the two fields of view.
  const double half_fov_y = 0.5 * fov_y_deg * std::numbers::pi / 180.0;
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const double half_fov_x = std::atan(std::tan(half_fov_y) * aspect);
  const double half_fov = std::min(half_fov_y, half_fov_x);
  const double distance = 1.05 * radius / std::sin(half_fov);
  const glm::dvec3 direction = glm::normalize(glm::dvec3(0.55, 0.45, 1.0));
  camera.eye = camera.target + distance * direction;
  fit_clip_planes(camera, bounds);
  return camera;
}

Camera resolve_camera(const CameraSpec& spec, const Bounds& bounds, const std::string& subject,
                      std::optional<int> width, std::optional<int> height) {
  Camera camera = spec.camera;
  const int given_width = camera.width, given_height = camera.height;
  if (width) camera.width = *width;
  if (height) camera.height = *height;
  if (camera.pinhole && (camera.width != given_width || camera.height != given_height) && camera.width >= 1 &&
      camera.height >= 1) {
    // A calibrated K at another resolution: the same image, with pixels of another size. Scaled
    // in the Half convention, where (0, 0) is the image's corner at every resolution.
    const double sx = double(camera.width) / given_width, sy = double(camera.height) / given_height;
    Pinhole k = pinhole_of(spec.camera, PixelCenters::Half);
    k.fx *= sx, k.cx *= sx, k.fy *= sy, k.cy *= sy;
    const PixelCenters stated = camera.pinhole->pixel_centers;
    camera.pinhole = k;
    camera.pinhole = pinhole_of(camera, stated);
  }
  if (camera.orthographic && camera.height != given_height && camera.height >= 1 && given_height >= 1)
    // The same view with pixels of another size, as a look-at camera keeps its vertical field of
    // view: the image's height in scene units is kept (pixels stay square).
    camera.orthographic->pixel_size *= double(given_height) / camera.height;
  if (!spec.has_clip) {
    if (bounds.empty())
      throw Error(ErrorKind::InvalidArgument, subject, "camera has no near/far and the scene is empty");
    fit_clip_planes(camera, bounds);
  }
  // A size given to this call is the caller's to get right (InvalidArgument); any other fault is
  // the spec's, which was read from a file (a camera file, a scene's cameras): FileFormat.
  if ((width && (*width < 1 || *width > kMaxImageSide)) || (height && (*height < 1 || *height > kMaxImageSide)))
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("image size {}x{} is outside 1..{} per side", camera.width, camera.height, kMaxImageSide));
  try {
    validate_camera(camera, subject);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::InvalidArgument) throw;
    throw Error(ErrorKind::FileFormat, e.subject(), e.detail());
  }
  return camera;
}

Camera scene_camera(const Scene& scene, const std::string& name, std::optional<int> width, std::optional<int> height) {
  std::string names;
  for (const NamedCamera& named : scene.cameras) {
    if (named.name == name)
      return resolve_camera(named.spec, scene.bounds, scene.source.string() + ": camera '" + name + "'", width, height);
    names += (names.empty() ? "" : ", ") + named.name;
  }
  throw Error(
      ErrorKind::InvalidArgument, scene.source.string(),
      fmt::format("no camera '{}' ({})", name, names.empty() ? "the scene has no cameras" : "cameras: " + names));
}

Camera frame_scene(const Scene& scene, int width, int height, double fov_y_deg) {
  if (scene.bounds.empty())
    throw Error(ErrorKind::InvalidArgument, scene.source.string(), "cannot frame an empty scene");
  const Camera camera = frame_bounds(scene.bounds, width, height, fov_y_deg);
  validate_camera(camera, scene.source.string() + ": automatic camera");
  return camera;
}

}  // namespace sightline
