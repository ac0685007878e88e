// COLMAP's camera models (ids, names and parameter lists of src/colmap/sensor/models.h) and the
// pinhole K and lens distortion of the ones that are OpenCV's models.
//
// What models.h says: SIMPLE_RADIAL (f, cx, cy, k) and RADIAL (f, cx, cy, k1, k2) are OpenCV's
// radial model with the other coefficients zero; OPENCV (fx, fy, cx, cy, k1, k2, p1, p2) and
// FULL_OPENCV (fx, fy, cx, cy, k1, k2, p1, p2, k3, k4, k5, k6) are OpenCV's (FULL_OPENCV's radial
// factor the rational (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6));
// OPENCV_FISHEYE (fx, fy, cx, cy, k1, k2, k3, k4) is cv2.fisheye's theta_d = theta (1 + k1 theta^2 +
// ... + k4 theta^8) with theta = atan(r), a fisheye even with k1..k4 = 0. FOV's factor is 1 at
// omega = 0. The other fisheyes (and FOV with omega != 0) are not one of Sightline's two models.
#include <fmt/format.h>

#include <sightline/error.hpp>

#include "mesh/camera_files/colmap_model_p.hpp"

namespace sightline::camera_files {
namespace {

using D = Distortion;

// Ids 0..11 in COLMAP's order. Newer COLMAP ids (12 and up) are reported as unknown.
constexpr ColmapModelInfo kModels[] = {
    {0, "SIMPLE_PINHOLE", 3, true, ColmapLens::OpenCv, {}, {}},
    {1, "PINHOLE", 4, false, ColmapLens::OpenCv, {}, {}},
    {2, "SIMPLE_RADIAL", 4, true, ColmapLens::OpenCv, {"k"}, {&D::k1}},
    {3, "RADIAL", 5, true, ColmapLens::OpenCv, {"k1", "k2"}, {&D::k1, &D::k2}},
    {4, "OPENCV", 8, false, ColmapLens::OpenCv, {"k1", "k2", "p1", "p2"}, {&D::k1, &D::k2, &D::p1, &D::p2}},
    {5, "OPENCV_FISHEYE", 8, false, ColmapLens::Fisheye, {"k1", "k2", "k3", "k4"}, {&D::k1, &D::k2, &D::k3, &D::k4}},
    {6, "FULL_OPENCV", 12, false, ColmapLens::OpenCv, {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"},
     {&D::k1, &D::k2, &D::p1, &D::p2, &D::k3, &D::k4, &D::k5, &D::k6}},
    {7, "FOV", 5, false, ColmapLens::PinholeAtZero, {"omega"}, {}},
    {8, "SIMPLE_RADIAL_FISHEYE", 4, true, ColmapLens::Unsupported, {}, {}},
    {9, "RADIAL_FISHEYE", 5, true, ColmapLens::Unsupported, {}, {}},
    {10, "THIN_PRISM_FISHEYE", 12, false, ColmapLens::Unsupported, {}, {}},
    {11, "RAD_TAN_THIN_PRISM_FISHEYE", 16, false, ColmapLens::Unsupported, {}, {}},
};

constexpr const char* kAcceptedModels =
    "SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV, FULL_OPENCV, OPENCV_FISHEYE and FOV with omega = 0";

}  // namespace

const ColmapModelInfo* colmap_model_by_id(std::int64_t id) {
  for (const ColmapModelInfo& model : kModels)
    if (model.id == id) return &model;
  return nullptr;
}

const ColmapModelInfo* colmap_model_by_name(std::string_view name) {
  for (const ColmapModelInfo& model : kModels)
    if (name == model.name) return &model;
  return nullptr;
}

ColmapIntrinsics colmap_intrinsics(const ColmapCamera& camera, const std::string& subject) {
  const ColmapModelInfo& model = *camera.model;
  if (model.lens == ColmapLens::Unsupported)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("camera model {} (camera {}) is not supported: the models read are {}", model.name,
                            camera.id, kAcceptedModels));
  // Parameters: f, cx, cy or fx, fy, cx, cy, then the distortion coefficients.
  const std::vector<double>& p = camera.params;
  const std::size_t first_extra = model.one_focal ? 3 : 4;
  ColmapIntrinsics out;
  out.k.fx = p[0];
  out.k.fy = model.one_focal ? p[0] : p[1];
  out.k.cx = p[first_extra - 2];
  out.k.cy = p[first_extra - 1];
  out.k.pixel_centers = PixelCenters::Half;  // COLMAP: "the upper left pixel center has coordinate (0.5, 0.5)"
  if (model.lens == ColmapLens::PinholeAtZero) {
    if (p[first_extra] != 0.0)
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("camera model {} (camera {}) with {} = {} is not supported: the models read are {}",
                              model.name, camera.id, model.extra_names[0], p[first_extra], kAcceptedModels));
    return out;
  }

  // Each coefficient into its Distortion field; an OpenCV-type model with all of them zero is a pinhole.
  Distortion d;
  d.model = model.lens == ColmapLens::Fisheye ? Distortion::Model::Fisheye : Distortion::Model::OpenCv;
  std::string source = fmt::format("camera model {} (camera {})", model.name, camera.id);
  bool any = false;
  for (std::size_t i = first_extra; i < p.size(); ++i) {
    d.*model.extra_fields[i - first_extra] = p[i];
    source += fmt::format(", {} = {}", model.extra_names[i - first_extra], p[i]);
    any = any || p[i] != 0.0;
  }
  if (any || d.model == Distortion::Model::Fisheye) out.lens = FileLens{d, std::move(source)};
  return out;
}

}  // namespace sightline::camera_files
