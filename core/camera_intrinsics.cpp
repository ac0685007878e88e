// Cameras from OpenCV intrinsics and extrinsics, from OpenGL camera-to-world poses, and back
// (sightline/camera.hpp states the conventions). The view basis is glm::lookAt's: right =
// forward x up, true up = right x forward.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <sightline/camera.hpp>
#include <sightline/error.hpp>

#include "core/lens_distortion.hpp"
#include "core/view_transform.hpp"

namespace sightline {
namespace {

bool finite(const glm::dmat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// (cx, cy) moved from one pixel-centre convention to another: a pixel centre is at u = x in
// Integer and at u = x + 0.5 in Half.
double convert_centre(double c, PixelCenters from, PixelCenters to) {
  if (from == to) return c;
  return to == PixelCenters::Half ? c + 0.5 : c - 0.5;
}

// Before K: fx and fy are judged against the image's size, and an unset size (Open3D's -1 x -1)
// is the fault to name.
void check_image_size(int width, int height, const char* subject) {
  if (width < 1 || width > kMaxImageSide || height < 1 || height > kMaxImageSide)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("image size {}x{} is outside 1..{} per side", width, height, kMaxImageSide));
}

void check_extrinsic(const glm::dmat4& e, const char* subject, const char* name) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(e[c][r]))
        throw Error(ErrorKind::InvalidArgument, subject, fmt::format("{} has a non-finite entry", name));
  if (e[0][3] != 0.0 || e[1][3] != 0.0 || e[2][3] != 0.0 || e[3][3] != 1.0)
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("{}'s last row must be [0, 0, 0, 1]", name));
  const glm::dmat3 r(e);
  const glm::dmat3 should_be_identity = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c)
    for (int j = 0; j < 3; ++j)
      if (std::abs(should_be_identity[c][j] - (c == j ? 1.0 : 0.0)) > 1e-6)
        throw Error(ErrorKind::InvalidArgument, subject,
                    fmt::format("{}'s rotation part is not orthonormal (R^T R differs from I by {} at ({}, {}))", name,
                                should_be_identity[c][j] - (c == j ? 1.0 : 0.0), j, c));
  if (glm::determinant(r) < 0.0)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("{}'s rotation part is a reflection (determinant -1)", name));
}

// The camera at pose world_to_camera (OpenCV axes, already checked) with intrinsics k.
Camera posed_camera(const glm::dmat4& e, const Pinhole& k, int width, int height, double near, double far,
                    const char* subject) {
  // Rows of R are the camera axes in world space: x right, y down, z forward.
  const glm::dmat3 rt = glm::transpose(glm::dmat3(e));
  const glm::dvec3 t(e[3]);
  Camera camera;
  camera.eye = -(rt * t);
  // The target one eye-distance away, so that target - eye keeps the direction's digits far from
  // the origin too.
  camera.target = camera.eye + rt * glm::dvec3(0.0, 0.0, std::max(1.0, glm::length(camera.eye)));
  camera.up = -(rt * glm::dvec3(0.0, 1.0, 0.0));
  camera.fov_y_deg = 2.0 * std::atan(0.5 * height / k.fy) * 180.0 / 3.14159265358979323846;
  camera.width = width;
  camera.height = height;
  camera.near = near;
  camera.far = far;
  camera.pinhole = k;
  validate_camera(camera, subject);
  return camera;
}

}  // namespace

Camera camera_from_intrinsics(const CameraIntrinsics& intrinsics, int width, int height, double near, double far) {
  constexpr const char* kSubject = "intrinsics";
  const glm::dmat3& k = intrinsics.k;
  if (!finite(k)) throw Error(ErrorKind::InvalidArgument, kSubject, "K has a non-finite entry");
  if (k[1][0] != 0.0)
    throw Error(ErrorKind::InvalidArgument, kSubject,
                fmt::format("K has a skew of {} (K[0][1]); only skew-free pinholes are supported", k[1][0]));
  if (k[0][1] != 0.0 || k[0][2] != 0.0 || k[1][2] != 0.0 || k[2][2] != 1.0)
    throw Error(ErrorKind::InvalidArgument, kSubject, "K must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]");
  const Pinhole pinhole{k[0][0], k[1][1], k[2][0], k[2][1], intrinsics.pixel_centers};
  check_image_size(width, height, kSubject);
  if (!(pinhole.fx > 0.0) || !(pinhole.fy > 0.0))
    throw Error(ErrorKind::InvalidArgument, kSubject,
                fmt::format("fx and fy must be > 0, got {} and {}", pinhole.fx, pinhole.fy));
  check_extrinsic(intrinsics.world_to_camera, kSubject, "world_to_camera");
  return posed_camera(intrinsics.world_to_camera, pinhole, width, height, near, far, kSubject);
}

Camera camera_from_pose(const glm::dmat4& camera_to_world, const Pinhole& k, int width, int height, double near,
                        double far) {
  constexpr const char* kSubject = "pose";
  check_extrinsic(camera_to_world, kSubject, "camera_to_world");
  // OpenGL axes (x right, y up, z backwards) to OpenCV's (x right, y down, z forward): flip y and z.
  const glm::dmat3 r_c2w(camera_to_world);
  const glm::dmat3 flip(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, -1));
  const glm::dmat3 r = flip * glm::transpose(r_c2w);
  glm::dmat4 world_to_camera(r);
  world_to_camera[3] = glm::dvec4(-(r * glm::dvec3(camera_to_world[3])), 1.0);
  check_image_size(width, height, kSubject);
  if (!(k.fx > 0.0) || !(k.fy > 0.0))
    throw Error(ErrorKind::InvalidArgument, kSubject, fmt::format("fx and fy must be > 0, got {} and {}", k.fx, k.fy));
  return posed_camera(world_to_camera, k, width, height, near, far, kSubject);
}

Pinhole pinhole_of(const Camera& camera, PixelCenters centers) {
  if (camera.orthographic)
    throw Error(ErrorKind::InvalidArgument, "camera",
                "an orthographic camera has no K (intrinsics are a pinhole's): use its pixel_size");
  if (camera.pinhole) {
    Pinhole k = *camera.pinhole;
    k.cx = convert_centre(k.cx, k.pixel_centers, centers);
    k.cy = convert_centre(k.cy, k.pixel_centers, centers);
    k.pixel_centers = centers;
    return k;
  }
  const ViewTransform view = make_view_transform(camera);
  const double f = 0.5 * camera.height * view.scale_y;
  return {f, f, convert_centre(0.5 * (camera.width - 1), PixelCenters::Integer, centers),
          convert_centre(0.5 * (camera.height - 1), PixelCenters::Integer, centers), centers};
}

CameraIntrinsics intrinsics_of(const Camera& camera, PixelCenters centers) {
  const Pinhole k = pinhole_of(camera, centers);
  const ViewTransform view = make_view_transform(camera);
  CameraIntrinsics out;
  out.pixel_centers = centers;
  out.k = glm::dmat3(1.0);
  out.k[0][0] = k.fx;
  out.k[1][1] = k.fy;
  out.k[2][0] = k.cx;
  out.k[2][1] = k.cy;
  // Rows of R: right, down (-up), forward.
  const glm::dmat3 rt(view.right, -view.up, view.forward);  // columns = rows of R
  const glm::dmat3 r = glm::transpose(rt);
  out.world_to_camera = glm::dmat4(r);
  out.world_to_camera[3] = glm::dvec4(-(r * camera.eye), 1.0);
  return out;
}

CameraIntrinsics intrinsics_of(const Camera& camera) {
  return intrinsics_of(camera, camera.pinhole ? camera.pinhole->pixel_centers : PixelCenters::Integer);
}

std::vector<glm::dvec2> project_points(const Camera& camera, std::span<const glm::dvec3> points) {
  std::vector<glm::dvec2> out;
  out.reserve(points.size());
  if (camera.orthographic) {
    const ViewTransform view = make_view_transform(camera);
    const double size = camera.orthographic->pixel_size;
    for (const glm::dvec3& p : points) {
      const glm::dvec3 d = p - view.eye;
      out.emplace_back(glm::dot(d, view.right) / size + 0.5 * (camera.width - 1),
                       -glm::dot(d, view.up) / size + 0.5 * (camera.height - 1));
    }
    return out;
  }
  const CameraIntrinsics in = intrinsics_of(camera);
  const glm::dmat3 r(in.world_to_camera);
  const glm::dvec3 t(in.world_to_camera[3]);
  const double fx = in.k[0][0], fy = in.k[1][1], cx = in.k[2][0], cy = in.k[2][1];
  for (const glm::dvec3& p : points) {
    const glm::dvec3 c = r * p + t;
    // As cv2.projectPoints: divided by Z whatever its sign, and not divided at Z = 0.
    const double inv_z = c.z != 0.0 ? 1.0 / c.z : 1.0;
    glm::dvec2 n(c.x * inv_z, c.y * inv_z);
    if (camera.distortion) n = distort_normalized(*camera.distortion, n);
    out.emplace_back(fx * n.x + cx, fy * n.y + cy);
  }
  return out;
}

}  // namespace sightline
