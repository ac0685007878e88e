// Cameras from OpenCV / Open3D intrinsics and extrinsics, and back (sightline/camera.hpp states the
// conventions). The view basis is glm::lookAt's: right = forward x up, true up = right x forward.
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <numbers>

#include <sightline/camera.hpp>
#include <sightline/error.hpp>

#include "core/view_transform.hpp"

namespace sightline {
namespace {

constexpr const char* kSubject = "intrinsics";

bool finite(const glm::dmat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

}  // namespace

Camera camera_from_intrinsics(const CameraIntrinsics& intrinsics, int width, int height, double near, double far) {
  const glm::dmat3& k = intrinsics.k;
  const glm::dmat4& e = intrinsics.world_to_camera;
  // Check K: a pinhole with square pixels, centred on the image.
  if (!finite(k)) throw Error(ErrorKind::InvalidArgument, kSubject, "K has a non-finite entry");
  if (k[1][0] != 0.0 || k[0][1] != 0.0 || k[0][2] != 0.0 || k[1][2] != 0.0 || k[2][2] != 1.0)
    throw Error(ErrorKind::InvalidArgument, kSubject, "K must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] (no skew)");
  const double fx = k[0][0], fy = k[1][1], cx = k[2][0], cy = k[2][1];
  if (!(fx > 0.0) || !(fy > 0.0))
    throw Error(ErrorKind::InvalidArgument, kSubject, fmt::format("fx and fy must be > 0, got {} and {}", fx, fy));
  if (std::abs(fx - fy) > 1e-9 * fy)
    throw Error(ErrorKind::InvalidArgument, kSubject,
                fmt::format("fx ({}) and fy ({}) differ: Sightline's pixels are square", fx, fy));
  const double centre_x = 0.5 * (width - 1), centre_y = 0.5 * (height - 1);
  if (std::abs(cx - centre_x) > 1e-6 || std::abs(cy - centre_y) > 1e-6)
    throw Error(ErrorKind::InvalidArgument, kSubject,
                fmt::format("the principal point ({}, {}) is not the image centre ({}, {}) of a {}x{} image; "
                            "off-centre principal points are not supported",
                            cx, cy, centre_x, centre_y, width, height));
  // Check [R | t]: affine, R a rotation.
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(e[c][r]))
        throw Error(ErrorKind::InvalidArgument, kSubject, "world_to_camera has a non-finite entry");
  if (e[0][3] != 0.0 || e[1][3] != 0.0 || e[2][3] != 0.0 || e[3][3] != 1.0)
    throw Error(ErrorKind::InvalidArgument, kSubject, "world_to_camera's last row must be [0, 0, 0, 1]");
  const glm::dmat3 r(e);
  const glm::dmat3 should_be_identity = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c)
    for (int j = 0; j < 3; ++j)
      if (std::abs(should_be_identity[c][j] - (c == j ? 1.0 : 0.0)) > 1e-6)
        throw Error(ErrorKind::InvalidArgument, kSubject, "world_to_camera's rotation part is not orthonormal");
  if (glm::determinant(r) < 0.0)
    throw Error(ErrorKind::InvalidArgument, kSubject,
                "world_to_camera's rotation part is a reflection (determinant -1)");

  // Camera rows of R are the camera axes in world space: x right, y down, z forward.
  const glm::dmat3 rt = glm::transpose(r);
  const glm::dvec3 t(e[3]);
  Camera camera;
  camera.eye = -(rt * t);
  camera.target = camera.eye + rt * glm::dvec3(0.0, 0.0, 1.0);
  camera.up = -(rt * glm::dvec3(0.0, 1.0, 0.0));
  camera.fov_y_deg = 2.0 * std::atan(0.5 * height / fy) * 180.0 / std::numbers::pi;
  camera.width = width;
  camera.height = height;
  camera.near = near;
  camera.far = far;
  validate_camera(camera, kSubject);
  return camera;
}

CameraIntrinsics intrinsics_of(const Camera& camera) {
  const ViewTransform view = make_view_transform(camera);
  CameraIntrinsics out;
  const double fy = 0.5 * camera.height * view.scale_y;
  out.k = glm::dmat3(1.0);
  out.k[0][0] = fy;
  out.k[1][1] = fy;
  out.k[2][0] = 0.5 * (camera.width - 1);
  out.k[2][1] = 0.5 * (camera.height - 1);
  // Rows of R: right, down (-up), forward.
  glm::dmat3 rt(view.right, -view.up, view.forward);  // columns = rows of R
  const glm::dmat3 r = glm::transpose(rt);
  out.world_to_camera = glm::dmat4(r);
  const glm::dvec3 t = -(r * camera.eye);
  out.world_to_camera[3] = glm::dvec4(t, 1.0);
  return out;
}

}  // namespace sightline
