// A camera file's cameras completed for rendering: the clip planes these files lack come from
// the scene (or the caller), the rest is resolve_camera's, as for the command.
#include <cmath>
#include <fmt/format.h>

#include <sightline/camera_files.hpp>
#include <sightline/error.hpp>

#include "mesh/camera_fit.hpp"

namespace sightline {
namespace {

std::string subject_of(const std::filesystem::path& path, const std::string& name) {
  return fmt::format("{}: camera '{}'", path.string(), name);
}

}  // namespace

std::vector<FileCamera> read_cameras(const std::filesystem::path& path, const Scene& scene) {
  std::vector<FileCamera> out;
  for (const NamedCamera& c : read_camera_file(path))
    out.push_back({c.name, resolve_camera(c.spec, scene.bounds, subject_of(path, c.name))});
  return out;
}

std::vector<FileCamera> read_cameras(const std::filesystem::path& path, double near, double far) {
  // The clip planes are the caller's: their faults are InvalidArgument, the file's FileFormat.
  if (!std::isfinite(near) || !(near > 0.0) || !std::isfinite(far) || !(far > near))
    throw Error(ErrorKind::InvalidArgument, path.string(),
                fmt::format("clip planes near {} and far {}: need 0 < near < far", near, far));
  std::vector<FileCamera> out;
  for (NamedCamera c : read_camera_file(path)) {
    if (!c.spec.has_clip) {
      c.spec.camera.near = near;
      c.spec.camera.far = far;
      c.spec.has_clip = true;
    }
    out.push_back({c.name, resolve_camera(c.spec, Bounds{}, subject_of(path, c.name))});
  }
  return out;
}

}  // namespace sightline
