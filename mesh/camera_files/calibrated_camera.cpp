// One calibrated camera from a camera file: made by camera_from_intrinsics / camera_from_pose, whose
// checks (a rotation, positive focal lengths, validate_camera) are the only ones, then given its lens
// distortion and checked again by validate_camera (a folding distortion), with the errors restated
// as errors in the file.
#include <fmt/format.h>

#include <sightline/error.hpp>

#include "mesh/camera_files/camera_files_p.hpp"

namespace sightline::camera_files {
namespace {

// A camera file's bad value is the file's fault, not the caller's: InvalidArgument becomes
// FileFormat, the subject ("intrinsics", "pose") becomes the file and image.
template <typename MakeCamera>
NamedCamera checked_camera(const std::string& subject, std::string name, const std::optional<FileLens>& lens,
                           MakeCamera&& make) {
  NamedCamera named;
  named.name = std::move(name);
  try {
    named.spec.camera = make();
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::InvalidArgument) throw;
    throw Error(ErrorKind::FileFormat, subject, e.detail());
  }
  // The pinhole passed: what validate_camera refuses now is the distortion's fault.
  if (lens) {
    named.spec.camera.distortion = lens->distortion;
    try {
      validate_camera(named.spec.camera, subject);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::InvalidArgument) throw;
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("{}: lens distortion refused: {}", lens->source, e.detail()));
    }
  }
  named.spec.has_size = true;
  named.spec.has_clip = false;
  return named;
}

}  // namespace

NamedCamera calibrated_camera(const std::string& subject, std::string name, const CameraIntrinsics& intrinsics,
                              int width, int height, const std::optional<FileLens>& lens) {
  return checked_camera(subject, std::move(name), lens, [&] {
    return camera_from_intrinsics(intrinsics, width, height, kPlaceholderNear, kPlaceholderFar);
  });
}

NamedCamera posed_camera(const std::string& subject, std::string name, const glm::dmat4& camera_to_world,
                         const Pinhole& k, int width, int height, const std::optional<FileLens>& lens) {
  return checked_camera(subject, std::move(name), lens, [&] {
    return camera_from_pose(camera_to_world, k, width, height, kPlaceholderNear, kPlaceholderFar);
  });
}

std::string item_subject(const std::string& file, const char* what, const std::string& name) {
  return fmt::format("{}: {} '{}'", file, what, name);
}

}  // namespace sightline::camera_files
