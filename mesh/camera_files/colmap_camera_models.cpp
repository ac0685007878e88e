// COLMAP's camera models (ids, names and parameter lists of src/colmap/sensor/models.h) and the
// pinhole K of the ones that are pinholes once undistorted.
#include <fmt/format.h>

#include <sightline/error.hpp>

#include "mesh/camera_files/colmap_model_p.hpp"

namespace sightline::camera_files {
namespace {

// Ids 0..11 in COLMAP's order. OPENCV_FISHEYE and the other fisheyes project with theta = atan(r)
// (OpenCVFisheyeCameraModel::Distortion: du = u * thetad / r - u, non-zero with k1..k4 = 0), so no
// coefficient values make them a pinhole. Newer COLMAP ids (12 and up) are reported as unknown.
constexpr ColmapModelInfo kModels[] = {
    {0, "SIMPLE_PINHOLE", 3, true, true, {}},
    {1, "PINHOLE", 4, true, false, {}},
    {2, "SIMPLE_RADIAL", 4, true, true, {"k"}},
    {3, "RADIAL", 5, true, true, {"k1", "k2"}},
    {4, "OPENCV", 8, true, false, {"k1", "k2", "p1", "p2"}},
    {5, "OPENCV_FISHEYE", 8, false, false, {}},
    {6, "FULL_OPENCV", 12, true, false, {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"}},
    {7, "FOV", 5, true, false, {"omega"}},  // FOVCameraModel::Distortion's factor is 1 at omega = 0
    {8, "SIMPLE_RADIAL_FISHEYE", 4, false, true, {}},
    {9, "RADIAL_FISHEYE", 5, false, true, {}},
    {10, "THIN_PRISM_FISHEYE", 12, false, false, {}},
    {11, "RAD_TAN_THIN_PRISM_FISHEYE", 16, false, false, {}},
};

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

Pinhole colmap_pinhole(const ColmapCamera& camera, const std::string& subject) {
  const ColmapModelInfo& model = *camera.model;
  if (!model.pinhole)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("camera model {} (camera {}) is a fisheye, not a pinhole (it maps angle to radius even "
                            "with zero coefficients): not supported yet",
                            model.name, camera.id));
  // Parameters: f, cx, cy or fx, fy, cx, cy, then the distortion coefficients.
  const std::vector<double>& p = camera.params;
  const std::size_t first_extra = model.one_focal ? 3 : 4;
  for (std::size_t i = first_extra; i < p.size(); ++i)
    if (p[i] != 0.0)
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("camera model {} (camera {}) with {} = {}: lens distortion is not supported yet",
                              model.name, camera.id, model.extra_names[i - first_extra], p[i]));
  Pinhole k;
  k.fx = p[0];
  k.fy = model.one_focal ? p[0] : p[1];
  k.cx = p[first_extra - 2];
  k.cy = p[first_extra - 1];
  k.pixel_centers = PixelCenters::Half;  // COLMAP: "the center of the upper left most pixel has coordinate (0.5, 0.5)"
  return k;
}

}  // namespace sightline::camera_files
